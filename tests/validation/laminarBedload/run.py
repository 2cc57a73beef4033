#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Laminar bedload validation: a featureless bed of mobile spheres
sheared by laminar closed-channel flow, the mean particle flow rate against
the fit of Kidanemariam & Uhlmann (2014, IJMF): <q_p>/q_v = 1.66 Theta^3.08,
q_v = Ga^2 nu.

Per point: the bed settled by DEM only (tests/testlib/ibmcase.py
fixed_bed_case), its layer on the wall held fixed, the laminar profile over
the bed held fixed (mode fixedBed) for --spinup, then released (mode
coupled) for --time; the bed analysis function objects record q_p and the
flow parameters at each write.
Units: D = 1, u_g = 1 (so nu = 1/Ga).  The bulk velocity is set from the
target Shields number of the parabolic profile over the fluid height h_f
above the bed, Theta_Pois = 6 nu u_b/(h_f u_g^2); Ga is the same at every
point, Re_b varies.

    python3 tests/validation/laminarBedload/run.py [--theta 0.3,0.45,0.2]
        [--ga 3] [--resolution 8] [--bed 5] [--fluid 7] [--spinup T] [--time T]
        [--viscous explicit|crankNicolson|auto] [--virtual-mass C]
        [--dt-scale F] [--substeps N] [--inner-fluid integral|rigid] [--span L]
        [--passes N] [--retraction R] [--convection linear|cubic]
        [--average T0]
        [--reuse] [--extend T] [--until T [--chunk C] [--budget S]]
        [--trial] [--table]

--bed and --fluid set the depth of the settled bed and of the clear fluid
above it (in D; the box is 8 D x (bed + fluid) x 4 D, 26 spheres per D of
bed).  --viscous sets the viscous scheme: explicit at diffusion number 0.45
(the default), crankNicolson at the convective limit (CFL 0.5 on 1.5 u_b) up
to 4 times that step, or auto: Crank-Nicolson where that gains at least 1.25x.
Each finished point is merged into tests/results/laminar-bedload.json.
--virtual-mass sets the free spheres' virtualMass (immersedBoundaryProperties;
the library's default 1; below 8 cells per D a bed needs 2-3).
The factors of the error budget: --dt-scale F multiplies the fluid time
step (0.5: half the step); --substeps N sets the DEM substeps per contact
duration (particlesProperties substepsPerContact, default 10);
--inner-fluid, --passes and --retraction set immersedBoundaryProperties
innerFluid, nPasses and retraction; --span L sets
the box's spanwise width L_z in D (default 4; the bed keeps its depth);
--convection sets fvSolution RK3 convection (default fourthOrder; the points
run before it was the default are those with convection linear).
--states DIR gives saved particle states (DIR/<time>/centre, d) for the
interface from the plane average of a case run without particleFlux's
solidFraction.dat.
--reuse only re-analyses the finished cases in tests/work/ (a point that
has run is never started afresh: without --reuse run.py stops); --extend T
continues them to T D/u_g after the release; --until T continues a point
(after its run, --reuse or --extend) in chunks of C D/u_g (default 50) up to T, and
starts no chunk that would end later than S seconds after the command.  --trial runs
a short point (tests/work/laminarBedload-trial) and prints its figures
without writing the JSON.  --table prints the README's table from the JSON.

Each point of the default setting (no factor, the default virtual mass) is
checked against BOUND (README): <q_p>/q_v against 1.66 Theta_Pois^3.08 at
the measured Theta_Pois, every particle kept; exit 1 outside, or when a run
stopped.  --quick: the --trial point at Theta_Pois 0.3 (tests/work/
quick-laminarBedload, no JSON), its flux against QUICK_BOUND.
"""
import argparse
import json
import math
import os
import re
import struct
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

RESULT = os.path.join(HERE, "..", "..", "results", "laminar-bedload.json")
# <q_p>/q_v against 1.66 Theta_Pois^3.08 - 1 at the measured Theta_Pois, bed
# 10 D, fluid 12 D: D/dx 8 -37%, -27%, -23%, -18% at 0.2, 0.25, 0.3, 0.35;
# D/dx 10 -10%, -24% at 0.25, 0.3.  Two runs of one point part by up to 18%
# (README), so the band is the reference's, symmetric: nearer the law never fails
BOUND = (-0.45, 0.45)
# quick (the --trial point, 2 D/u_g after the release, still accelerating): -84.5%
# (virtualMass 0: -84.5% too; innerFluid rigid diverges)
QUICK_BOUND = (-0.87, -0.82)
# The coupling's fixes that change the flux, in each point ("coupling code"):
# earlier points say which fix they ran before (their keys too)
CODE = "current: the inner-fluid integral over the moving volume"
BOX = (8.0, 12.0, 4.0)      # L_x, L_y, L_z in D: a bed of 5 D, 7 D of clear fluid
PARTICLES = 130             # a settled bed of about 5 D
BED, FLUID = 5.0, 7.0       # the defaults of --bed and --fluid (D)
FIXED_BELOW = 1.0           # the layer on the wall is held (centres below 1 D)
FUNCTIONS = """functions
{
    bed  { type bedInterface; libs ("libbedAnalysis.so"); executeControl writeTime;
           writeControl writeTime; writeFields no; }
    flux { type particleFlux; libs ("libbedAnalysis.so"); executeControl writeTime;
           writeControl writeTime; }
    flow { type bedFlowParameters; libs ("libbedAnalysis.so"); executeControl writeTime;
           writeControl writeTime; channel closed; }
}
"""


# (option, type, help): every option but the flags takes a value; absent,
# each keeps the default main() gives it
OPTIONS = (
    ("--theta", str, "Theta_Pois of the points, comma-separated (0.3,0.45,0.2)"),
    ("--ga", float, "Galileo number (3)"),
    ("--resolution", int, "D/dx (8)"),
    ("--spinup", float, "flow over the fixed bed before the release [D/u_g] (3; --trial 0.5)"),
    ("--time", float, "after the release [D/u_g] (40; --trial 2)"),
    ("--write", float, "write interval [D/u_g] (0.5; --trial 0.1)"),
    ("--bed", float, "depth of the settled bed [D] (5)"),
    ("--fluid", float, "depth of the clear fluid above it [D] (7)"),
    ("--viscous", str, "explicit (default), crankNicolson or auto"),
    ("--virtual-mass", float, "immersedBoundaryProperties virtualMass (library default 1)"),
    ("--dt-scale", float, "multiplies the fluid time step, in [0.1, 1]"),
    ("--substeps", int, "DEM substeps per contact duration (substepsPerContact, 10)"),
    ("--inner-fluid", str, "immersedBoundaryProperties innerFluid: integral or rigid"),
    ("--passes", int, "immersedBoundaryProperties nPasses"),
    ("--retraction", float, "immersedBoundaryProperties retraction [dx]"),
    ("--span", float, "spanwise width L_z [D] (4)"),
    ("--convection", str, "fvSolution RK3 convection: fourthOrder (default), linear or cubic"),
    ("--states", str, "saved particle states DIR/<time>/centre, d for the interface"),
    ("--extend", float, "continue the finished cases to this time after the release [D/u_g]"),
    ("--until", float, "continue a point in chunks up to this time [D/u_g]"),
    ("--chunk", float, "the chunks of --until [D/u_g] (50)"),
    ("--budget", float, "start no chunk that would end later than this after the command [s]"),
    ("--average", float, "start of the averaging window [D/u_g] (a third past the spin-up)"),
)
FLAGS = (("--reuse", "only re-analyse the finished cases in tests/work/"),
         ("--trial", "a short point (tests/work/laminarBedload-trial); prints its figures, "
                     "writes no JSON"),
         ("--table", "print the README's table from the JSON"),
         ("--quick", "the --trial point at Theta_Pois 0.3 (tests/work/quick-laminarBedload) "
                     "against its bound; writes no JSON"))
ARGS = None


def parse(argv=None):
    """The command line (argparse: unknown options are refused, --help
    prints the usage)."""
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], allow_abbrev=False,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="\n\n".join(__doc__.split("\n\n")[2:]))
    for name, kind, text in OPTIONS:
        ap.add_argument(name, type=kind, default=None, help=text)
    for name, text in FLAGS:
        ap.add_argument(name, action="store_true", help=text)
    return ap.parse_args(argv)


def given(name):
    """The option is on the command line (a value of 0 too: 0 == False)."""
    value = getattr(ARGS, name[2:].replace("-", "_"))
    return value is not None and value is not False


def arg(name, default, kind=float):
    """The option's value, default when it is not given."""
    value = getattr(ARGS, name[2:].replace("-", "_"))
    return default if value is None else kind(value)


def fit(theta):
    return 1.66 * theta ** 3.08


def control(case, endTime, dt, writeInterval):
    text = fc.control_dict(endTime, dt, writeInterval,
                           "adjustTimeStep no; maxCo 0.8; maxDi 0.5; progressInterval 200;\n"
                           + FUNCTIONS)
    # binary: an ascii write of this grid costs tens of steps
    text = text.replace("purgeWrite 0; writeFormat ascii;", "purgeWrite 4; writeFormat binary;")
    fc.write(case, "system/controlDict", text)


def fix_bottom_layer(case):
    """Hold the spheres with centres below FIXED_BELOW: free spheres on the
    smooth wall roll, and the whole bed then creeps (0.06 u_g at Theta 0.3)."""
    centres = ic.read_cloud_field(case, "0", "centre")
    flags = [1 if c[1] < FIXED_BELOW else 0 for c in centres]
    path = os.path.join(case, "0", "lagrangian", "particles", "fixed")
    text, count = re.subn(r"\n%d\{0\}\n" % len(flags),
                          "\n%d\n(\n%s\n)\n" % (len(flags), "\n".join(map(str, flags))),
                          open(path).read())
    if count != 1:
        raise RuntimeError("unexpected form of %s" % path)
    with open(path, "w") as f:
        f.write(text)
    return sum(flags)


def set_entry(case, rel, keyword, value):
    """Set 'keyword value;' in a dictionary file: replace the entry, or
    append it when the file has none."""
    path = os.path.join(case, rel)
    text, count = re.subn(r"\b%s\s+[^;]*;" % keyword, "%s %s;" % (keyword, value),
                          open(path).read())
    if count > 1:
        raise RuntimeError("%d entries %s in %s" % (count, keyword, path))
    with open(path, "w") as f:
        f.write(text if count else text + "%s %s;\n" % (keyword, value))


def set_up(name, theta, Ga, N, bed=BED, fluid=FLUID, viscous="explicit", virtualMass=None,
           factors=None):
    """The settled bed (about `bed` D deep under `fluid` D of clear fluid),
    with nu and the flow rate for Theta_Pois = theta.  factors: the
    error-budget options (dt-scale, substeps, inner-fluid, span)."""
    factors = factors or {}
    span = factors.get("span", BOX[2])
    box = (BOX[0], bed + fluid, span)
    n = tuple(int(round(x * N)) for x in box)
    case, info, L = ic.fixed_bed_case(name, n, 1.0,
                                      int(round(PARTICLES * bed / BED * span / BOX[2])),
                                      resolution=N)
    hb, hf = info["bed height / D"], info["fluid height 2H / D"]
    info["fixed particles"] = fix_bottom_layer(case)
    nu = 1.0 / Ga
    u_b = theta * hf * Ga / 6.0
    fc.constant_dicts(case, nu, ("flowRate", u_b * hf / L[1]))
    U = [(u_b * 6 * e * (1 - e) if e > 0 else 0.0, 0.0, 0.0)
         for e in ((y - hb) / hf for (_, y, _) in fc.cell_centres(n, L))]
    fc.write_fields(case, fc.channel_patches(), U=fc.vector_list(U))
    h = 1.0 / N
    dtCFL, dtDiff = 0.5 * h / (1.5 * u_b), 0.45 * h * h / (3 * nu)
    # auto: Crank-Nicolson where the convective limit allows a step 1.25x the
    # explicit viscous one or more (the forcing dominates the step, so CN
    # adds little to it), capped at 4x (held bed: force -1.1% at 4x)
    if viscous == "auto":
        viscous = "crankNicolson" if dtCFL >= 1.25 * dtDiff else "explicit"
    dt = min(dtCFL, dtDiff) if viscous == "explicit" else min(dtCFL, 4 * dtDiff)
    dt *= factors.get("dt-scale", 1.0)
    # down to 4 significant digits: times of 12 digits name the time
    # directories exactly (a restart at 3.00591526602642 looked for 3.00591526603)
    unit = 10.0 ** (math.floor(math.log10(dt)) - 3)
    dt = math.floor(dt / unit) * unit
    if viscous != "explicit":
        path = os.path.join(case, "system", "fvSolution")
        text, count = re.subn(r"viscousScheme \w+;", "viscousScheme %s;" % viscous, open(path).read())
        if count != 1:
            raise RuntimeError("no viscousScheme in %s" % path)
        fc.write(case, "system/fvSolution", text)
    if virtualMass is not None:
        fc.write(case, "constant/immersedBoundaryProperties",
                 ic.ibm_dict(retraction=0.3) + "virtualMass %g;\n" % virtualMass)
        info["virtual mass"] = virtualMass
    if "substeps" in factors:
        set_entry(case, "constant/particlesProperties", "substepsPerContact", factors["substeps"])
    for key, word in (("passes", "nPasses"), ("retraction", "retraction")):
        if key in factors:
            set_entry(case, "constant/immersedBoundaryProperties", word, factors[key])
    if "inner-fluid" in factors:
        set_entry(case, "constant/immersedBoundaryProperties", "innerFluid",
                  factors["inner-fluid"])
    info["convection"] = factors.get("convection", "fourthOrder")
    ic.set_convection(case, info["convection"])
    info["factors"] = factors
    info.update({"nu": nu, "Ga": Ga, "u_b (target)": u_b, "Re_b (target)": u_b * hf / nu,
                 "Theta_Pois (target)": theta, "deltaT": dt, "grid": list(n),
                 "viscous scheme": viscous, "deltaT / explicit viscous limit": dt / dtDiff,
                 "box / D": list(L), "diffusion number": 3 * nu * dt / h ** 2,
                 "CFL (1.5 u_b)": 1.5 * u_b * dt / h})
    return case, info


def run_point(name, theta, Ga, N, spinup, T, writes, bed=BED, fluid=FLUID, viscous="explicit",
              virtualMass=None, factors=None):
    case, info = set_up(name, theta, Ga, N, bed, fluid, viscous, virtualMass, factors)
    dt = info["deltaT"]
    info["spin-up end time"] = spinup
    fc.write(case, "constant/couplingProperties", "mode fixedBed;\n")
    control(case, spinup, dt, spinup / max(1, round(spinup / writes)))
    start = time.time()
    fc.run(case, ["nice", "-n", "10", "ibmDemFoam"], "ibmDemFoam-spinup")
    info["spin-up wall time [s]"] = time.time() - start
    ic.release_bed(case)
    control(case, spinup + T, dt, writes)
    info["coupled wall time [s]"] = 0.0
    save_setup(case, info)   # before the run: a run stopped from outside can be analysed
    start = time.time()
    fc.run(case, ["nice", "-n", "10", "ibmDemFoam"], "ibmDemFoam")
    info["coupled wall time [s]"] = time.time() - start
    save_setup(case, info)
    return case


def save_setup(case, info):
    with open(os.path.join(case, "setup.json"), "w") as f:
        json.dump(info, f, indent=1)


def extend(case, T, writes):
    """Continue a finished point to T D/u_g after the release, with the
    convection it ran with (a set-up that names none ran linear, the
    default of then)."""
    path = os.path.join(case, "setup.json")
    info = json.load(open(path))
    control(case, info["spin-up end time"] + T, info["deltaT"], writes)
    if "convection" not in open(os.path.join(case, "system", "fvSolution")).read():
        ic.set_convection(case, info.get("convection", "linear"))
    parts = info.setdefault("extensions", [])
    parts.append(T)
    save_setup(case, info)
    start = time.time()
    fc.run(case, ["nice", "-n", "10", "ibmDemFoam"], "ibmDemFoam-ext%d" % len(parts))
    info["coupled wall time [s]"] += time.time() - start
    save_setup(case, info)


def in_chunks(case, until, chunk, writes, deadline):
    """Extend a point by `chunk` D/u_g at a time up to `until` after the
    release; no chunk is started that would end after `deadline` (epoch s),
    judged by the wall time per D/u_g so far."""
    while True:
        info = json.load(open(os.path.join(case, "setup.json")))
        done = float(fc.latest_time(case)) - info["spin-up end time"]
        # a step that does not divide the write interval ends a run past its
        # last write: within one interval of the end is done
        if done >= until - writes - 1e-6:
            return
        target = min(until, done + chunk)
        rate = info["coupled wall time [s]"] / max(done, 1e-9)
        if deadline and time.time() + rate * (target - done) > deadline:
            print("in_chunks: no time left for %g -> %g D/u_g (%.0f s per D/u_g)"
                  % (done, target, rate), flush=True)
            return
        extend(case, target, writes)


def coupled_logs(case):
    info = json.load(open(os.path.join(case, "setup.json")))
    # a chunk still running has no log yet (fc.run writes it at the end)
    paths = [os.path.join(case, "log.ibmDemFoam" + s) for s in
             [""] + ["-ext%d" % (i + 1) for i in range(len(info.get("extensions", [])))]]
    return [open(p).read() for p in paths if os.path.exists(p)]


def series(case, fo, name):
    """Rows of postProcessing/<fo>/*/<name>, in time order, each time once."""
    root = os.path.join(case, "postProcessing", fo)
    rows = {}
    for d in os.listdir(root):
        if not os.path.exists(os.path.join(root, d, name)):
            continue    # a file added by a later build: only the later starts have it
        for l in open(os.path.join(root, d, name)):
            if l.strip() and l[0] != "#":
                v = [float(x) for x in l.split()]
                rows[v[0]] = v
    return [rows[t] for t in sorted(rows)]


def window_stats(values, blocks=4):
    """Mean, the standard error from the spread of `blocks` block means
    (correlated samples), and the block means."""
    if len(values) < 2 * blocks:
        raise SystemExit("run.py: %d samples in the averaging window, fewer than %d: run longer"
                         " or write more often (--write)" % (len(values), 2 * blocks))
    k = len(values) // blocks
    means = [sum(values[i * k:(i + 1) * k]) / k for i in range(blocks)]
    m = sum(values) / len(values)
    s = math.sqrt(sum((b - sum(means) / blocks) ** 2 for b in means) / (blocks - 1))
    return m, s / math.sqrt(blocks), means


def history(rows, t0, width, scale):
    """[[bin start, bin end, mean of column 1 / scale]] over bins of `width` after t0."""
    bins = {}
    for r in rows:
        if r[0] > t0:
            bins.setdefault(int((r[0] - t0 - 1e-9) // width), []).append(r[1])
    return [[t0 + k * width, t0 + (k + 1) * width, sum(v) / len(v) / scale]
            for k, v in sorted(bins.items())]


def analyse(case, t0_average, states=None):
    info = json.load(open(os.path.join(case, "setup.json")))
    spinup = info["spin-up end time"]
    flux = [r for r in series(case, "flux", "flux.dat") if r[0] >= t0_average]
    flow = [r for r in series(case, "flow", "flowParameters.dat") if r[0] >= t0_average]
    Ga, nu = info["Ga"], info["nu"]
    qv = Ga * Ga * nu
    q, q_se, q_blocks = window_stats([r[1] for r in flux])
    # flowParameters: time h_b h_f u_b Re_b u_tau Re_tau Theta Ga H/D gradP tau_top tau_b
    # tau_fit; Theta "bed shear" from tau_fit: u_g = Ga nu/D, D = (h_f/2)/(H/D)
    # (rows of 10 columns, from builds before gradP: their Theta is tau_fit's)
    th, th_se, _ = window_stats([r[13] / (r[8] * nu * r[9] / (0.5 * r[2])) ** 2
                                 if len(r) > 13 else r[7] for r in flow])
    thp, _, _ = window_stats([6 * nu * r[3] / r[2] for r in flow])
    hb = sum(r[1] for r in flow) / len(flow)
    logs = coupled_logs(case)
    steps = sum(len(re.findall(r"^Time = ", log, re.M)) for log in logs)
    spin_log = open(os.path.join(case, "log.ibmDemFoam-spinup")).read()
    steps_spin = len(re.findall(r"^Time = ", spin_log, re.M))
    try:
        parts, ns = ic.step_parts(case, "ibmDemFoam" + ("-ext%d" % len(logs[1:]) if logs[1:] else ""))
    except ValueError:   # a run stopped from outside has no timing report
        parts, ns = None, None
    nEnd = int(re.findall(r"bedInterface bed: (\d+) particles", logs[-1])[-1])
    point = {
        "Theta_Pois target": info["Theta_Pois (target)"],
        "Ga": Ga, "Re_b": info["Re_b (target)"], "u_b / u_g": info["u_b (target)"],
        "averaging window (t u_g/D)": [flux[0][0], flux[-1][0]],
        "released at (t u_g/D)": spinup,
        "samples": len(flux),
        "q_p / q_v history (means over 25 D/u_g from the release)": history(
            series(case, "flux", "flux.dat"), spinup, 25.0, qv),
        "q_p / q_v": {"value": q / qv, "standard error": q_se / qv,
                      "block means (4 blocks)": [b / qv for b in q_blocks],
                      "drift: last block / first block - 1": q_blocks[-1] / q_blocks[0] - 1},
        "Theta (bed shear, bedFlowParameters)": {"value": th, "standard error": th_se},
        "particle Reynolds number of the bed shear, Theta Ga^2": th * Ga * Ga,
        "Theta_Pois = 6 nu u_b/(h_f u_g^2), measured h_f": thp,
        "bed height h_b / D (window mean)": hb,
        "reference 1.66 Theta^3.08 at Theta (bed shear)": fit(th),
        "error at Theta (bed shear)": q / qv / fit(th) - 1,
        "reference 1.66 Theta^3.08 at Theta_Pois": fit(thp),
        "error at Theta_Pois": q / qv / fit(thp) - 1,
        "cost": {"cells": info["cells"], "grid": info["grid"], "D/dx": info["D/dx"],
                 "particles": info["particles"], "particles at the end": nEnd,
                 "particles held fixed (centres below 1 D)": info["fixed particles"],
                 "steps fixedBed": steps_spin, "steps coupled": steps,
                 "deltaT (D/u_g)": info["deltaT"],
                 "viscous scheme": info.get("viscous scheme", "explicit"),
                 "deltaT / explicit viscous limit": info.get("deltaT / explicit viscous limit"),
                 "diffusion number": info["diffusion number"],
                 "CFL (1.5 u_b)": info["CFL (1.5 u_b)"],
                 "settle wall time [s]": info["settle wall time [s]"],
                 "spin-up wall time [s]": info["spin-up wall time [s]"],
                 "coupled wall time [s]": info["coupled wall time [s]"],
                 "cores": 1, "wall time per cell-step [ns] (coupled)": ns,
                 "step time by part [s] (coupled)": parts},
        "bed": {"bed height / D at the start": info["bed height / D"],
                "fluid height h_f / D at the start": info["fluid height 2H / D"],
                "box / D": info["box / D"],
                "solid fraction inside the bed": info[
                    "bed solid fraction (1 D above the wall to 1 D below the top)"]},
    }
    depth = flux_depth(case, t0_average, hb, qv)
    if depth:
        point["flux density <phi_p u_p>_xz(y)"] = depth
    plane = interface_factor(case, t0_average, qv, q, states)
    if plane:
        point["interface from the x-z plane average of phi_p"] = plane
    point["convection"] = info.get("convection", "linear")
    if info.get("factors"):
        point["factors"] = info["factors"]
    if "stopped" in info:
        point["stopped"] = info["stopped"]
    return point


THRESHOLDS = (0.05, 0.1, 0.2)


def plane_fraction_rows(case, states=None):
    """[(time, <phi_p>_xz(y) per layer)]: particleFlux's solidFraction.dat,
    or, for a case run without it, computed from particle states saved in
    the folder states/<time>/{centre,d} (exact sphere-layer volumes)."""
    root = os.path.join(case, "postProcessing", "flux")
    if any(os.path.exists(os.path.join(root, d, "solidFraction.dat")) for d in os.listdir(root)):
        return [(r[0], r[1:]) for r in series(case, "flux", "solidFraction.dat")]
    if not states:
        return None
    info = json.load(open(os.path.join(case, "setup.json")))
    (Lx, Ly, Lz), ny = info["box / D"], info["grid"][1]
    rows = []
    for t in sorted(os.listdir(states), key=float):
        if not all(os.path.exists(os.path.join(states, t, f)) for f in ("centre", "d")):
            continue
        x = read_state_field(os.path.join(states, t, "centre"), 3)
        d = read_state_field(os.path.join(states, t, "d"), 1)
        rows.append((float(t), layer_fractions(x, d, Ly, ny, Lx, Lz)))
    return rows


def read_state_field(path, width):
    """A lagrangian field written binary or ascii: a list of floats
    (width 1) or of tuples."""
    raw = open(path, "rb").read()
    head_end = raw.index(b"}", raw.index(b"FoamFile")) + 1
    body = raw[head_end:]
    m = re.search(rb"\n\s*(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == b"{":
        v = [float(x) for x in re.findall(rb"[-+0-9.eE]+", body[m.end():body.index(b"}", m.end())])]
        return [tuple(v) if width > 1 else v[0]] * n
    if b"binary" in raw[:head_end]:
        vals = struct.unpack("<%dd" % (n * width), body[m.end():m.end() + 8 * n * width])
    else:
        vals = [float(x) for x in re.findall(rb"[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?",
                                             body[m.end():])][:n * width]
    return [tuple(vals[i * width:(i + 1) * width]) for i in range(n)] if width > 1 else list(vals)


def layer_fractions(x, d, Ly, ny, Lx, Lz):
    """<phi_p>_xz in each of ny layers of [0, Ly]: the spheres' exact volumes."""
    h = Ly / ny
    below = lambda s, r: math.pi * (r * r * (max(-r, min(r, s)) + r)
                                    - (max(-r, min(r, s)) ** 3 + r ** 3) / 3)
    phi = [0.0] * ny
    for c, dd in zip(x, d):
        r = dd / 2
        for j in range(max(0, int((c[1] - r) // h)), min(ny - 1, int((c[1] + r) // h)) + 1):
            phi[j] += below((j + 1) * h - c[1], r) - below(j * h - c[1], r)
    return [p / (Lx * Lz * h) for p in phi]


def crossing(phi, h, threshold):
    """The height where phi falls below threshold, searched from the top."""
    for j in range(len(phi) - 1, 0, -1):
        if phi[j - 1] >= threshold > phi[j]:
            return (j - 0.5) * h + (phi[j - 1] - threshold) / (phi[j - 1] - phi[j]) * h
    return None


def interface_factor(case, t0, qv, q, states=None):
    """The analysis factor: h_b and h_f from the x-z plane average of
    phi_p at each threshold, Theta_Pois = 6 nu u_b/(h_f u_g^2) with the flow
    rate of bedFlowParameters (u_b h_f), and <q_p>/q_v's error against
    the reference there."""
    rows = plane_fraction_rows(case, states)
    if not rows:
        return None
    info = json.load(open(os.path.join(case, "setup.json")))
    Ly, ny, nu = info["box / D"][1], info["grid"][1], info["nu"]
    flow = {round(r[0], 6): r for r in series(case, "flow", "flowParameters.dat")}
    out = {}
    for thr in THRESHOLDS:
        hb, thp = [], []
        for t, phi in rows:
            f = flow.get(round(t, 6))
            y = crossing(phi, Ly / ny, thr)
            if t < t0 or f is None or y is None:
                continue
            hf = Ly - y
            hb.append(y)
            thp.append(6 * nu * f[3] * f[2] / hf / hf)
        if len(thp) < 8:
            return None
        m = sum(thp) / len(thp)
        out["threshold %g" % thr] = {
            "samples": len(thp), "h_b / D": sum(hb) / len(hb), "Theta_Pois": m,
            "reference 1.66 Theta_Pois^3.08": fit(m), "error": q / qv / fit(m) - 1}
    return out


def flux_depth(case, t0, hb, qv):
    """Window mean of particleFlux's fluxDensity (written by builds from
    the current particleFlux), and the share of <q_p> carried below h_b and h_b - 2 D."""
    root = os.path.join(case, "postProcessing", "flux")
    if not any(os.path.exists(os.path.join(root, d, "fluxDensity.dat")) for d in os.listdir(root)):
        return None
    rows = [r for r in series(case, "flux", "fluxDensity.dat") if r[0] >= t0]
    header = next(l for d in sorted(os.listdir(root), key=float)
                  if os.path.exists(os.path.join(root, d, "fluxDensity.dat"))
                  for l in open(os.path.join(root, d, "fluxDensity.dat")) if l[0] == "#")
    y = [float(v) for v in header.split("=")[1].split()]
    f = [sum(r[j + 1] for r in rows) / len(rows) for j in range(len(y))]
    dy = y[1] - y[0]
    total = sum(f) * dy
    return {"window": [rows[0][0], rows[-1][0]], "samples": len(rows),
            "y / D": y, "value / u_g": f,
            "share of <q_p> below h_b": sum(v for v, yy in zip(f, y) if yy < hb) * dy / total,
            "share of <q_p> below h_b - 2 D": sum(v for v, yy in zip(f, y) if yy < hb - 2)
            * dy / total,
            "integral / q_v (= <q_p>/q_v over these samples)": total / qv}


def power_law(pts):
    """a, k of q = a Theta^k, least squares in logs."""
    x = [math.log(t) for t, _ in pts]
    y = [math.log(q) for _, q in pts]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    k = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
    return math.exp(my - k * mx), k


def table():
    """The README's table from the JSON, and the power law through each
    series' points (a series: the points whose keys differ only in the
    Theta_Pois set: one Ga, box, D/dx, virtual mass, factors, convection and
    coupling code)."""
    print("| Ga | bed, fluid / D | D/Δx, virtual mass, code | Θ_Pois set | Re_b | viscous, Δt/Δt_visc | window (t u_g/D)"
          " | Θ bed shear | Θ_Pois measured | ⟨q_p⟩/q_v ± s.e. | drift | 1.66 Θ^3.08 (bed shear)"
          " | error | at Θ_Pois: ref, error | share below h_b − 2 D | steps | wall time, 1 core |")
    print("|" + "---|" * 17)
    series = {}
    for key, p in json.load(open(RESULT))["points"].items():
        q, c, b = p["q_p / q_v"], p["cost"], p["bed"]
        th = p["Theta (bed shear, bedFlowParameters)"]["value"]
        thp = p["Theta_Pois = 6 nu u_b/(h_f u_g^2), measured h_f"]
        box = "%.1f, %.1f" % (b["bed height / D at the start"], b["fluid height h_f / D at the start"])
        depth = p.get("flux density <phi_p u_p>_xz(y)")
        deep = depth["share of <q_p> below h_b - 2 D"] if depth else None
        vm = float(key.split("virtual mass ")[1].split(",")[0]) if "virtual mass " in key else 1
        code = "%d, %g, %s" % (c["D/dx"], vm, p["coupling code"].split(":")[0])
        series.setdefault(key.split(", ", 1)[1], []).append((th, thp, q["value"], deep))
        print("| %g | %s | %s | %g | %.0f | %s, %.2f | %.1f–%.1f | %.3f | %.3f | %.4f ± %.4f | %+.0f%%"
              " | %.4f | %+.0f%% | %.4f, %+.0f%% | %s | %d + %d | %.0f s |" % (
                  p["Ga"], box, code, p["Theta_Pois target"], p["Re_b"],
                  {"crankNicolson": "CN"}.get(c.get("viscous scheme", "explicit"), "explicit"),
                  c.get("deltaT / explicit viscous limit") or 1.0,
                  p["averaging window (t u_g/D)"][0], p["averaging window (t u_g/D)"][1], th, thp,
                  q["value"], q["standard error"], 100 * q["drift: last block / first block - 1"],
                  p["reference 1.66 Theta^3.08 at Theta (bed shear)"],
                  100 * p["error at Theta (bed shear)"], p["reference 1.66 Theta^3.08 at Theta_Pois"],
                  100 * p["error at Theta_Pois"],
                  "%.0f%%" % (100 * depth["share of <q_p> below h_b - 2 D"]) if depth else "–",
                  c["steps fixedBed"], c["steps coupled"],
                  c["settle wall time [s]"] + c["spin-up wall time [s]"]
                  + c["coupled wall time [s]"]))
    for name, pts in series.items():
        # all points, and those whose bed holds below its mobile layer (the
        # fit's regime): less than a quarter of the flux 2 D below h_b
        held = [p for p in pts if p[3] is not None and p[3] < 0.25]
        for label, sub in (("all %d points" % len(pts), pts),
                           ("the %d points with < 25%% of the flux 2 D below h_b" % len(held),
                            held)):
            if len(sub) < 2 or (sub is held and len(held) == len(pts)):
                continue
            a, k = power_law([(t, q) for t, _, q, _ in sub])
            ap, kp = power_law([(t, q) for _, t, q, _ in sub])
            print("\n%s, %s: <q_p>/q_v = %.2f Theta^%.2f with Theta from the bed shear, "
                  "%.2f Theta_Pois^%.2f (least squares; the reference: 1.66 Theta_Pois^3.08)"
                  % (name, label, a, k, ap, kp))


def main():
    global ARGS
    ARGS = parse()
    if given("--table"):
        return table()
    thetas = [float(x) for x in arg("--theta", "0.3,0.45,0.2", str).split(",")]
    Ga = arg("--ga", 3.0)
    N = arg("--resolution", 8, int)
    spinup = arg("--spinup", 3.0)
    T = arg("--time", 40.0)
    writes = arg("--write", 0.5)
    quick = given("--quick")
    if quick:
        thetas = [arg("--theta", 0.3)]
    if given("--trial") or quick:
        thetas, spinup, T = thetas[:1], arg("--spinup", 0.5), arg("--time", 2.0)
        writes = arg("--write", 0.1)
    load, started = os.getloadavg(), time.time()
    bed, fluid = arg("--bed", BED), arg("--fluid", FLUID)
    if not (2.0 <= bed <= 40.0 and 3.0 <= fluid <= 40.0):
        sys.exit("run.py: --bed must lie in [2, 40] and --fluid in [3, 40] D")
    viscous = arg("--viscous", "explicit", str)
    if viscous not in ("explicit", "crankNicolson", "auto"):
        sys.exit("run.py: --viscous must be explicit, crankNicolson or auto, not %s" % viscous)
    box = "" if (bed, fluid) == (BED, FLUID) else ", bed %g D, fluid %g D" % (bed, fluid)
    vm = arg("--virtual-mass", None)
    if vm is not None and not 0 <= vm <= 4:
        sys.exit("run.py: --virtual-mass must lie in [0, 4] (immersedBoundaryProperties virtualMass)")
    factors = {}
    if given("--dt-scale"):
        factors["dt-scale"] = arg("--dt-scale", 1.0)
        if not 0.1 <= factors["dt-scale"] <= 1.0:
            sys.exit("run.py: --dt-scale must lie in [0.1, 1]")
    if given("--substeps"):
        factors["substeps"] = arg("--substeps", 10, int)
        if not 1 <= factors["substeps"] <= 1000:
            sys.exit("run.py: --substeps must lie in [1, 1000] (substepsPerContact)")
    if given("--inner-fluid"):
        factors["inner-fluid"] = arg("--inner-fluid", "integral", str)
        if factors["inner-fluid"] not in ("integral", "rigid"):
            sys.exit("run.py: --inner-fluid must be integral or rigid")
    if given("--passes"):
        factors["passes"] = arg("--passes", 2, int)
        if not 1 <= factors["passes"] <= 20:
            sys.exit("run.py: --passes must lie in [1, 20] (immersedBoundaryProperties nPasses)")
    if given("--retraction"):
        factors["retraction"] = arg("--retraction", 0.3)
        if not 0 <= factors["retraction"] <= 0.5:
            sys.exit("run.py: --retraction must lie in [0, 0.5] (immersedBoundaryProperties"
                     " retraction)")
    if given("--span"):
        factors["span"] = arg("--span", BOX[2])
        if not 2.0 <= factors["span"] <= 40.0:
            sys.exit("run.py: --span must lie in [2, 40] D")
    if given("--convection"):
        conv = arg("--convection", "fourthOrder", str)
        if conv not in ("fourthOrder", "linear", "cubic"):
            sys.exit("run.py: --convection must be fourthOrder, linear or cubic (fvSolution RK3 "
                     "convection), not %s" % conv)
        if conv != "fourthOrder":
            factors["convection"] = conv
    check = vd.Bounds("laminar bedload" + (" (quick)" if quick else ""))
    tag = "".join(", %s %s" % (k, v) for k, v in sorted(factors.items()))
    ftag = "".join("-%s%s" % (k, v) for k, v in sorted(factors.items()))
    for theta in thetas:
        key = "Theta_Pois %g, D/dx %d, Ga %g%s%s%s" % (
            theta, N, Ga, box, "" if vm is None else ", virtual mass %g" % vm, tag)
        name = ("quick-laminarBedload%s%s" % ("" if vm is None else "-vm%g" % vm, ftag) if quick
                else "laminarBedload-trial" if given("--trial") else (
            "laminarBedload-%g-r%d-Ga%g%s%s%s" % (theta, N, Ga, "" if not box else
                                                 "-bed%g-fluid%g" % (bed, fluid),
                                                 "" if vm is None else "-vm%g" % vm, ftag)))
        case = os.path.join(fc.WORK, name)
        if given("--extend"):
            continued = float(fc.latest_time(case))
            extend(case, arg("--extend", T), writes)
        elif not given("--reuse"):
            if not quick and not given("--trial") and \
                    os.path.exists(os.path.join(case, "setup.json")):
                # a long point is never started afresh over its own results
                sys.exit("run.py: %s has run already: --reuse [--until T] analyses [and "
                         "continues] it; remove the folder to start it afresh"
                         % fc.project_path(case))
            case = run_point(name, theta, Ga, N, spinup, T, writes, bed, fluid, viscous, vm,
                             factors)
        if given("--until"):
            budget = arg("--budget", None)
            in_chunks(case, arg("--until", T), arg("--chunk", 50.0), writes,
                      started + budget if budget else None)
        info = json.load(open(os.path.join(case, "setup.json")))
        t_end = float(fc.latest_time(case))
        t0 = arg("--average", None)
        t0 = t0 if t0 is not None else info["spin-up end time"] + (t_end - info["spin-up end time"]) / 3
        point = analyse(case, t0, arg("--states", None, str))
        print(json.dumps(point, indent=1), flush=True)
        check.that(point["cost"]["particles at the end"] == point["cost"]["particles"],
                   "Theta_Pois %g: every particle kept (%d of %d)" % (
                       theta, point["cost"]["particles at the end"], point["cost"]["particles"]))
        if quick:
            check.within("Theta_Pois %g, %g D/u_g after the release: <q_p>/q_v against "
                         "1.66 Theta_Pois^3.08 - 1" % (theta, T),
                         point["error at Theta_Pois"], *QUICK_BOUND)
        elif not factors and vm is None and not given("--trial"):
            check.within("Theta_Pois %g: <q_p>/q_v against 1.66 Theta_Pois^3.08 - 1" % theta,
                         point["error at Theta_Pois"], *BOUND)
        if given("--trial") or quick:
            continue
        # read just before the merge: points run side by side write the same file
        report = json.load(open(RESULT)) if os.path.exists(RESULT) else {"points": {}}
        point["commit"] = benchutil.git_commit()
        point["coupling code"] = CODE
        if given("--extend"):
            point["continued"] = ("from its state at t = %g u_g/D, by this commit (the earlier "
                                  "time run by the code of then)" % continued)
        report["points"][key] = point
        report.pop("command", None)   # the key of an earlier version
        report.update(meta(load))
        benchutil.write_json(RESULT, report)
    check.done()


def meta(load):
    return {
        "name": "laminar-bedload",
        "what": "featureless bed of mobile spheres (density ratio 2.5) under laminar closed-"
                "channel flow at constant flow rate, periodic in x and z; bed settled by DEM "
                "only, its layer on the wall (centres below 1 D) held fixed, flow over the "
                "fixed bed for 3 D/u_g, then released (mode coupled); units D = u_g = 1; viscous "
                "scheme per point (cost: viscous scheme, deltaT / explicit viscous limit), roma3, nPasses 2, retraction 0.3, the paper's contact "
                "parameters (k_n = 17000 submerged weight/D, eps_d 0.3, mu_c 0.4, "
                "Delta_c = D/10), nSubSteps auto",
        "reference": "Kidanemariam & Uhlmann (2014), Int. J. Multiphase Flow 67, 174-188: "
                     "<q_p>/q_v = 1.66 Theta^3.08, q_v = Ga^2 nu (fit to 24 simulations, "
                     "Theta there is Theta_Pois, from the parabolic profile)",
        "commands": ["python3 tests/validation/laminarBedload/run.py --spinup 3 --theta 0.3 "
                     "--ga 6 (with a box of 8 x 14.5 x 4 D)",
                     "python3 tests/validation/laminarBedload/run.py --theta T --time 50 "
                     "--until 500 --chunk 50 --budget 5400 for T = 0.3, 0.45, 0.6, the three "
                     "side by side on the 2 cores (2026-12-17/18, 23:51-01:17 UTC); the "
                     "budget ended each at 300 D/u_g; then --reuse for the flux density",
                     "python3 tests/validation/laminarBedload/run.py --theta T --bed 10 --fluid 12 "
                     "--viscous auto --time 25 --until 300 --chunk 25 --budget 7200 for T = 0.2, "
                     "0.3, 0.45, 0.6 side by side (2026-12-18 02:21-04:21 UTC), then --reuse "
                     "--until 300 (0.45, 0.6) on a free core each until 04:33"],
        "averaging": "q_p = <q_p>_x of particleFlux at every write (every 0.5 D/u_g), "
                     "averaged over the window; standard error from 4 block means",
        "machine": benchutil.machine(load),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "cores": 1,
    }


if __name__ == "__main__":
    vd.guarded(main)
