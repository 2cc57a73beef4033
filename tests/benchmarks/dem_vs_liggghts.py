#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""DEM benchmark (not a test): demFoam against Debian's LIGGGHTS 3.8.

Both codes run the same settling bed: the same box (periodic x and z, walls at
y = 0 and y = Ly), the same monodisperse spheres (same mass, same contact
distance), the same gravity, the same initial positions (one file written by
this script, read by both: demFoam's initialParticles 'file', LIGGGHTS's
read_data), the same linear spring-dashpot law (k_n, restitution 0.3 through
per-pair normal dashpots, viscous tangential force c_t = c_n capped by
Coulomb friction 0.4), the same fixed DEM time step and number of DEM steps,
at 1 and 2 ranks (split in x).  Reported: particle-steps per second (and per
core) of each code and their ratio ours / LIGGGHTS.

Mapping of the contact geometry.  demFoam's spheres of diameter D interact
when their gap is below the force range Dc (penetration Dc - gap), i.e. their
contact spheres have diameter D + Dc; a wall acts when the gap to it is below
Dc.  LIGGGHTS's spheres interact when they overlap.  So LIGGGHTS gets spheres
of diameter D + Dc with the density scaled by (D/(D + Dc))^3 (same mass) and
its walls Dc/2 outside ours: every normal penetration, hence every force, is
the same.  Differences that remain (stated in the JSON): LIGGGHTS's moment of
inertia (0.1 m (D+Dc)^2 instead of 0.1 m D^2) and lever arm (the contact
point instead of D/2), and demFoam's dashpot limiter for under-resolved
contacts (src/dem/README.md).

LIGGGHTS contact law: pair_style gran model hooke/stiffness tangential
no_history (absolute_damping off, the default: fix wall/gran of 3.8 does not
take the keyword), with per-type-pair k_n and gamman = our c_n of that pair
divided by its effective mass (LIGGGHTS multiplies by m_eff): particles type
1, walls type 2 via 'primitive type 2', so that the particle-particle
(m_eff = m/2) and particle-wall (m_eff = m) dashpots are ours exactly;
gammat = gamman (our default c_t = c_n) and coefficientFriction 0.4.
tangential no_history: F_t = -min(mu |F_n|,
gammat |u_t|) u_t/|u_t|, our viscous tangential law; 'history' would add a
tangential spring that demFoam does not have.

Timing: the wall clock (time.monotonic) of whole runs (the solver process, or
mpirun), a long run of N DEM steps minus a short run of n steps from the same
initial state, divided by N - n: start-up (reading, MPI start, first
neighbour search) cancels.  No output during the runs (write and thermo
intervals beyond the run).  Median over the repetitions; runs interleaved
(repetition, size, ranks, code).

MPI transport (2 ranks): demFoam copies large messages through shared memory
instead of Open MPI's single copy (platformTuning.H; 10% faster here).
LIGGGHTS runs with the same setting and with Open MPI's default; the faster of
the two is the baseline.

Usage (after '. etc/bashrc', on an otherwise idle machine):
    python3 tests/benchmarks/dem_vs_liggghts.py           # full: ~1e4 and ~1e5
        # particles, 1 and 2 ranks, 3 repetitions -> tests/results/dem-vs-liggghts.json
    python3 tests/benchmarks/dem_vs_liggghts.py --sizes 10000
        # full configuration without the 1e5 case (recorded as not run)
    python3 tests/benchmarks/dem_vs_liggghts.py --quick   # ~2000 particles, < 2 min
        # -> tests/work/benchmarks/dem-vs-liggghts-quick.json
Other options (--steps, --short-steps, --reps, --ranks, --output) override the
configuration; a run with anything but the full steps/reps/ranks writes under
tests/work/benchmarks/ only.  Work folders: tests/work/benchmarks/.
"""
import argparse
import datetime
import math
import os
import random
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

from testlib import foamcase as fc  # noqa: E402
from testlib.benchutil import fig, git_commit, machine, write_json  # noqa: E402

BENCH_WORK = os.path.join(fc.WORK, "benchmarks")
RESULTS = os.path.join(fc.PROJECT, "tests", "results")

# Physical parameters (units: D = 1, g = 1, rhoP = 2.5; SI labels)
D = 1.0                     # sphere diameter (demFoam)
DC = 0.1                    # demFoam force range Delta_c = D/10 (project default)
RHO = 2.5                   # particle density (demFoam)
G = 1.0                     # |g|, along -y; no buoyancy (LIGGGHTS has none)
KN_BY_WEIGHT = 17000.0      # k_n = 17000 W/D (the paper's stiffness)
EPS = 0.3                   # dry restitution
MU = 0.4                    # Coulomb friction
DT = 1e-3                   # DEM time step (both codes)
NSUB = 200                  # demFoam substeps per step, deltaT = NSUB DT: a DEM-only
                            # run has no fluid step, so one report per 200 DEM steps
                            # (LIGGGHTS: no thermo output)
SKIN = 0.1                  # neighbour skin (demFoam: D/10 built in; LIGGGHTS: neighbor)

# Initial cloud: jittered simple-cubic lattice of spacing S (contact diameter
# D + Dc plus Dc), jitter +-J per axis: no initial contact, solid fraction
# (pi/6) D^3 / S^3 = 0.303 of the spheres D at every size; NLAYERS layers,
# N random sites of the lattice occupied.
S = 1.2
J = 0.05
NLAYERS = 15
Y0 = D / 2 + DC + 0.15      # lowest layer's centre height (gap 0.1-0.2 to the wall)
HEADROOM = 2.0
SEED = 12345

MASS = RHO * math.pi / 6 * D ** 3
WEIGHT = MASS * G
KN = KN_BY_WEIGHT * WEIGHT / D
DL = D + DC                             # LIGGGHTS diameter
RHO_L = RHO * (D / DL) ** 3             # LIGGGHTS density, same mass


def cn(meff):
    le = math.log(EPS)
    return -2 * le * math.sqrt(meff * KN) / math.sqrt(math.pi ** 2 + le ** 2)


CN_PP = cn(MASS / 2)        # particle-particle
CN_PW = cn(MASS)            # particle-wall


def contact_time(meff, c):
    return math.pi / math.sqrt(KN / meff - (c / (2 * meff)) ** 2)


CODES = ("demFoam", "LIGGGHTS")
BASELINE = "LIGGGHTS"

# The MPI transport on one machine.  demFoam chooses copies through shared
# memory instead of Open MPI's single copy (platformTuning.H); LIGGGHTS runs
# with the same and, at 2 ranks, also with Open MPI's default: the faster of
# the two is the baseline.
TRANSPORT = "OMPI_MCA_btl_vader_single_copy_mechanism"
LIGGGHTS_DEFAULT_MPI = "LIGGGHTS, Open MPI default transport"


def codes(ranks):
    return CODES + ((LIGGGHTS_DEFAULT_MPI,) if ranks > 1 else ())

FULL = {"sizes": (10000, 100000), "steps": 2400, "short_steps": 400, "reps": 5,
        "ranks": (1, 2)}
QUICK = {"sizes": (2000,), "steps": 1000, "short_steps": 200, "reps": 3, "ranks": (1, 2)}


# ---------------------------------------------------------------------------
# Geometry and initial positions

def geometry(n):
    """Box and lattice for n particles."""
    nx = int(math.ceil(math.sqrt(n / NLAYERS)))
    L = (nx * S, Y0 + (NLAYERS - 1) * S + D / 2 + HEADROOM, nx * S)
    return nx, L


def positions(n):
    nx, L = geometry(n)
    rng = random.Random(SEED + n)
    sites = [(i, j, k) for j in range(NLAYERS) for i in range(nx) for k in range(nx)]
    chosen = sorted(rng.sample(range(len(sites)), n))
    out = []
    for s in chosen:
        i, j, k = sites[s]
        out.append(((i + 0.5) * S + rng.uniform(-J, J),
                    Y0 + j * S + rng.uniform(-J, J),
                    (k + 0.5) * S + rng.uniform(-J, J)))
    return out, L


# ---------------------------------------------------------------------------
# demFoam case

def dem_properties(datafile):
    return """rhoP %r;
rhoF 0;
g (0 %r 0);
buoyancy no;
nSubSteps %d;
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs
{
    forceRange %r;
    kn %r;
    epsD %r;
    muC %r;
}
initialParticles
{
    type file;
    fileCoeffs { file "%s"; }
}
""" % (RHO, -G, NSUB, DC, KN, EPS, MU, datafile)


def dem_control(steps):
    nfluid = steps // NSUB
    dT = NSUB * DT
    return """application demFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime %r;
deltaT %r; writeControl timeStep; writeInterval 100000000;
purgeWrite 0; writeFormat binary; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 12; runTimeModifiable false;
""" % (round(nfluid * dT, 12), dT)


def prepare_dem(root, n, pos, L, ranks):
    case = os.path.join(root, "demFoam-np%d" % ranks)
    os.makedirs(case)
    datafile = os.path.join(root, "particles.dat")
    patches = {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
               "ymin": ("bottom", "wall"), "ymax": ("top", "wall"),
               "zmin": ("zmin", "cyclic"), "zmax": ("zmax", "cyclic")}
    cells = tuple(max(2, int(round(L[d] / S))) for d in range(3))
    cells = (cells[0] + cells[0] % 2,) + cells[1:]      # even in x for 2 ranks
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(cells, L, patches))
    fc.write(case, "system/controlDict", dem_control(NSUB))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", "solvers {}\n")
    fc.write(case, "system/decomposeParDict",
             "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d 1 1); }\n"
             % (ranks, ranks))
    fc.write(case, "constant/particlesProperties", dem_properties(datafile))
    fc.run(case, ["blockMesh"], "blockMesh")
    if ranks > 1:
        fc.run(case, ["decomposePar", "-force"], "decomposePar")
    return case, cells


# ---------------------------------------------------------------------------
# LIGGGHTS case

def liggghts_input(steps, L, ranks):
    yw0, yw1 = -DC / 2, L[1] + DC / 2
    pair = lambda pp, pw: "%r %r %r %r" % (pp, pw, pw, pw)   # noqa: E731
    return """# settling bed, the same as demFoam's (dem_vs_liggghts.py)
atom_style granular
atom_modify map array
boundary p f p
newton off
communicate single vel yes
units si
processors %d 1 1
read_data data.bed
neighbor %r bin
neigh_modify delay 0 every 1 check yes
fix m1 all property/global kn peratomtypepair 2 %s
fix m2 all property/global kt peratomtypepair 2 %s
fix m3 all property/global gamman peratomtypepair 2 %s
fix m4 all property/global gammat peratomtypepair 2 %s
fix m5 all property/global coefficientFriction peratomtypepair 2 %s
pair_style gran model hooke/stiffness tangential no_history
pair_coeff * *
timestep %r
fix gravi all gravity %r vector 0.0 -1.0 0.0
fix wbot all wall/gran model hooke/stiffness tangential no_history primitive type 2 yplane %r
fix wtop all wall/gran model hooke/stiffness tangential no_history primitive type 2 yplane %r
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style custom step atoms ke c_rke
thermo %d
thermo_modify lost error norm no
run %d
""" % (ranks, SKIN, pair(KN, KN), pair(KN, KN), pair(CN_PP / (MASS / 2), CN_PW / MASS), pair(CN_PP / (MASS / 2), CN_PW / MASS),
       pair(MU, MU), DT, G, yw0, yw1, 100000000, steps)


def liggghts_data(pos, L):
    lo, hi = -DC / 2 - 0.01 * D, L[1] + DC / 2 + 0.01 * D
    lines = ["LIGGGHTS data file: settling bed (dem_vs_liggghts.py)", "",
             "%d atoms" % len(pos), "2 atom types", "",
             "0 %r xlo xhi" % L[0], "%r %r ylo yhi" % (lo, hi), "0 %r zlo zhi" % L[2],
             "", "Atoms", ""]
    for i, p in enumerate(pos):
        lines.append("%d 1 %r %r %.17g %.17g %.17g" % (i + 1, DL, RHO_L, p[0], p[1], p[2]))
    return "\n".join(lines) + "\n"


def prepare_liggghts(root, pos, L, ranks):
    case = os.path.join(root, "LIGGGHTS-np%d" % ranks)
    os.makedirs(case)
    with open(os.path.join(case, "data.bed"), "w") as f:
        f.write(liggghts_data(pos, L))
    return case


# ---------------------------------------------------------------------------
# Runs

def liggghts_binary():
    for name in ("liggghts", "lmp_auto"):
        if shutil.which(name):
            return name
    return None


def pinned(cmd, ranks, core=0):
    """1 rank: pinned to one core (both codes the same), as mpirun binds
    rank r to core r: the cores of a virtual machine need not be equally fast."""
    if ranks == 1 and shutil.which("taskset"):
        return ["taskset", "-c", str(core)] + cmd
    return cmd


def timed_run(code, case, ranks, steps, label, L, core=0):
    if code == "demFoam":
        fc.write(case, "system/controlDict", dem_control(steps))
        cmd = ["demFoam"] if ranks == 1 else ["mpirun", "-np", str(ranks), "demFoam",
                                              "-parallel"]
        log = os.path.join(case, "log.%s" % label)
        out = None
    else:
        with open(os.path.join(case, "in.bed"), "w") as f:
            f.write(liggghts_input(steps, L, ranks))
        log = os.path.join(case, "log.%s" % label)
        exe = liggghts_binary()
        cmd = [exe, "-in", "in.bed", "-log", log, "-screen", "none", "-echo", "none"]
        if ranks > 1:
            cmd = ["mpirun", "-np", str(ranks)] + cmd
        out = log + ".stdout"
    cmd = pinned(cmd, ranks, core)
    env = dict(os.environ, PWD=os.path.abspath(case))
    if code == "LIGGGHTS":
        env[TRANSPORT] = os.environ.get(TRANSPORT, "none")
    elif code == LIGGGHTS_DEFAULT_MPI:
        env.pop(TRANSPORT, None)
    with open(out or log, "w") as f:
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.monotonic()
        rc = subprocess.call(cmd, cwd=case, env=env, stdout=f, stderr=subprocess.STDOUT)
        wall = time.monotonic() - start
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        timed_run.cpu = (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)
    with open(log) as f:
        text = f.read()
    if code == "demFoam":
        done = len(re.findall(r"^Time = ", text, re.M)) * NSUB
        ok = rc == 0 and done == steps and re.search(r"^End\s*$", text, re.M)
    else:
        m = re.search(r"Loop time of \S+ on (\d+) procs for (\d+) steps with (\d+) atoms",
                      text)
        done = int(m.group(2)) if m else -1
        ok = rc == 0 and m and done == steps and int(m.group(1)) == ranks
    if not ok:
        extra = ""
        if out and os.path.exists(out):
            with open(out) as f:
                extra = f.read()[-2000:]
        raise fc.RunError("%s (%d ranks, %d steps) failed: exit %d, %d steps done, "
                          "log %s:\n%s\n%s" % (code, ranks, steps, rc, done, log,
                                               text[-3000:], extra))
    return wall, log, text


def liggghts_final(text):
    """Last thermo line: step atoms ke erotate."""
    rows = re.findall(r"^\s*(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s*$", text, re.M)
    if not rows:
        return {}
    step, atoms, ke, rke = rows[-1]
    return {"atoms at the end": int(atoms),
            "translational kinetic energy at the end": fig(float(ke), "J"),
            "rotational kinetic energy at the end": fig(float(rke), "J")}


def dem_final(text):
    """Last DEM lines of a demFoam log: particles, contacts, energies."""
    m = re.findall(r"^DEM: (\d+) particles .*?, (\d+) contacts, max overlap/Delta_c (\S+)",
                   text, re.M)
    e = re.findall(r"^DEM energy: kinetic (\S+) elastic (\S+)", text, re.M)
    if not m or not e:
        return {}
    return {"particles at the end": int(m[-1][0]), "contacts at the end": int(m[-1][1]),
            "max overlap / Delta_c at the end": float(m[-1][2]),
            "kinetic energy (translational + rotational) at the end": fig(float(e[-1][0]), "J"),
            "elastic energy at the end": fig(float(e[-1][1]), "J")}








def liggghts_version():
    try:
        return subprocess.check_output(["dpkg-query", "-W", "-f=${Version}", "liggghts"],
                                       text=True, stderr=subprocess.DEVNULL).strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="~2000 particles, few hundred steps (< 2 min); JSON to "
                         "tests/work/benchmarks/")
    ap.add_argument("--sizes", type=int, nargs="+",
                    help="particle counts (full default: 10000 100000); the full "
                         "configuration may leave out 100000, which is recorded")
    ap.add_argument("--steps", type=int, help="DEM steps of the long runs")
    ap.add_argument("--short-steps", type=int, help="DEM steps of the short runs subtracted")
    ap.add_argument("--reps", type=int, help="repetitions per configuration")
    ap.add_argument("--ranks", type=int, nargs="+", help="rank counts, e.g. 1 2")
    ap.add_argument("--output", help="JSON path (default: see module doc)")
    args = ap.parse_args()

    base = QUICK if args.quick else FULL
    cfg = dict(base)
    for key in ("sizes", "steps", "short_steps", "reps", "ranks"):
        v = getattr(args, key)
        if v is not None:
            cfg[key] = tuple(v) if isinstance(v, list) else v
    if not 0 <= cfg["short_steps"] < cfg["steps"]:
        ap.error("need 0 <= --short-steps < --steps")
    if cfg["steps"] % NSUB or cfg["short_steps"] % NSUB:
        ap.error("steps must be multiples of %d (demFoam substeps per step)" % NSUB)
    if cfg["reps"] < 3 and not args.quick:
        print("warning: fewer than 3 repetitions", flush=True)
    same_but_sizes = all(cfg[k] == FULL[k] for k in ("steps", "short_steps", "reps", "ranks"))
    full = (not args.quick) and same_but_sizes and set(cfg["sizes"]) <= set(FULL["sizes"])
    tag = ("dem-vs-liggghts" if full else "dem-vs-liggghts-quick" if cfg == QUICK
           else "dem-vs-liggghts-custom")
    output = args.output or (os.path.join(RESULTS, tag + ".json") if full
                             else os.path.join(BENCH_WORK, tag + ".json"))
    for tool in ("demFoam", "blockMesh", "decomposePar", "mpirun"):
        if shutil.which(tool) is None:
            sys.exit("%s not on PATH: run '. etc/bashrc' first" % tool)
    if liggghts_binary() is None:
        sys.exit("LIGGGHTS not found: apt-get install -y liggghts")

    sizes, steps, short, reps, ranks_list = (cfg["sizes"], cfg["steps"], cfg["short_steps"],
                                             cfg["reps"], cfg["ranks"])
    print("DEM vs LIGGGHTS: sizes %s, %d - %d steps of %g, %d repetitions, ranks %s, "
          "%d cores" % (" ".join(map(str, sizes)), steps, short, DT, reps,
                        " ".join(map(str, ranks_list)), os.cpu_count()), flush=True)
    t_start = time.monotonic()
    load_before = os.getloadavg()

    setups = {}
    for n in sizes:
        root = os.path.join(BENCH_WORK, "%s-%d" % (tag, n))
        shutil.rmtree(root, ignore_errors=True)
        os.makedirs(root)
        pos, L = positions(n)
        with open(os.path.join(root, "particles.dat"), "w") as f:
            f.write("# x y z d: %d spheres, dem_vs_liggghts.py\n" % n)
            for p in pos:
                f.write("%.17g %.17g %.17g %r\n" % (p[0], p[1], p[2], D))
        cases = {}
        for ranks in ranks_list:
            cases[("demFoam", ranks)], cells = prepare_dem(root, n, pos, L, ranks)
            cases[("LIGGGHTS", ranks)] = prepare_liggghts(root, pos, L, ranks)
        setups[n] = {"root": root, "L": L, "cases": cases, "cells": cells,
                     "lattice": geometry(n)[0]}
        print("  %d particles: box %.4g x %.4g x %.4g" % ((n,) + L), flush=True)

    runs, est, final = [], {}, {}
    for rep in range(1, reps + 1):
        for n in sizes:
            L = setups[n]["L"]
            for ranks in ranks_list:
                for code in codes(ranks):
                    case = setups[n]["cases"][(code if code in CODES else BASELINE, ranks)]
                    ws, _, _ = timed_run(code, case, ranks, short, "short.%d" % rep, L)
                    cs = timed_run.cpu
                    wl, _, text = timed_run(code, case, ranks, steps, "long.%d" % rep, L)
                    cl = timed_run.cpu
                    rate = n * (steps - short) / (wl - ws)
                    est.setdefault((n, ranks, code), []).append(rate)
                    final[(n, ranks, code)] = (dem_final(text) if code == "demFoam"
                                               else liggghts_final(text))
                    runs.append({"code": code, "particles": n, "ranks": ranks,
                                 "repetition": rep,
                                 "short run": {"steps": short, "wall": fig(ws, "s"),
                                               "cpu (all ranks)": fig(cs, "s")},
                                 "long run": {"steps": steps, "wall": fig(wl, "s"),
                                              "cpu (all ranks)": fig(cl, "s")},
                                 "particle-steps per second": fig(rate, "1/s")})
                    print("  rep %d  n %6d  %-8s %d rank%s  %7.2f s - %7.2f s -> %.4g "
                          "particle-steps/s" % (rep, n, code if code in CODES else
                                                "LIGGGHTS (Open MPI default)", ranks,
                                                "s" if ranks > 1 else " ", wl, ws, rate),
                          flush=True)

    # The cores of a VM need not be equally fast (another tenant on a
    # core's sibling): the same 1-rank run on each core, both codes
    core_speed = {}
    if shutil.which("taskset") and 1 in ranks_list:
        n = sizes[0]
        for code in CODES:
            case = setups[n]["cases"][(code, 1)]
            walls = []
            for core in range(os.cpu_count()):
                w, _, _ = timed_run(code, case, 1, steps, "core%d" % core,
                                    setups[n]["L"], core)
                walls.append(w)
            core_speed[code] = fig(walls, "s (wall of the %d-particle %d-step run on "
                                          "core 0, 1, ...)" % (n, steps))
            print("  %-8s %d particles, %d steps, on each core: %s s"
                  % (code, n, steps, " ".join("%.2f" % w for w in walls)), flush=True)

    results, ratios, best = {}, {}, {}
    for (n, ranks, code), rates in sorted(est.items()):
        med = statistics.median(rates)
        r = {"particles": n, "ranks": ranks,
             "particle-steps per second": fig(med, "1/s"),
             "particle-steps per second per core": fig(med / ranks, "1/s"),
             "time per particle-step": fig(1e9 / med, "ns"),
             "per repetition particle-steps per second": fig(rates, "1/s"),
             "spread over repetitions (max - min)": fig(max(rates) - min(rates), "1/s"),
             "best repetition particle-steps per second": fig(max(rates), "1/s")}
        r["state at the end of the last long run"] = final[(n, ranks, code)]
        results.setdefault(code, {})["%d particles, %d ranks" % (n, ranks)] = r
    # The baseline of each configuration: the faster LIGGGHTS (transport)
    baseline_code = {}
    for n in sizes:
        for ranks in ranks_list:
            k = "%d particles, %d ranks" % (n, ranks)
            baseline_code[k] = max((c for c in codes(ranks) if c != "demFoam"),
                                   key=lambda c: results[c][k]["particle-steps per second"]
                                   ["value"])
    for n in sizes:
        for ranks in ranks_list:
            k = "%d particles, %d ranks" % (n, ranks)
            them = results[baseline_code[k]][k]
            a = results["demFoam"][k]["particle-steps per second"]["value"]
            b = them["particle-steps per second"]["value"]
            ratios[k] = fig(a / b, "1 (demFoam / LIGGGHTS particle-steps per second, the "
                                   "faster LIGGGHTS transport: %s; equal core counts, so "
                                   "also per core)" % baseline_code[k])
            best[k] = fig(results["demFoam"][k]["best repetition particle-steps per second"]
                          ["value"]
                          / them["best repetition particle-steps per second"]["value"],
                          "1 (ratio of the best repetitions: less sensitive to a busy "
                          "machine, which only slows runs down)")
    # Each repetition's runs follow each other: their ratio sees the same
    # state of a shared machine
    paired = {}
    for n in sizes:
        for ranks in ranks_list:
            k = "%d particles, %d ranks" % (n, ranks)
            per_rep = [a / b for a, b in zip(est[(n, ranks, "demFoam")],
                                             est[(n, ranks, baseline_code[k])])]
            paired[k] = {"median": fig(statistics.median(per_rep), "1"),
                         "per repetition": fig(per_rep, "1")}
    speedup = {}
    if len(ranks_list) > 1:
        r0, r1 = ranks_list[0], ranks_list[-1]
        for code in CODES:
            for n in sizes:
                a = results[code]["%d particles, %d ranks" % (n, r0)]
                b = results[code]["%d particles, %d ranks" % (n, r1)]
                s = (b["particle-steps per second"]["value"]
                     / a["particle-steps per second"]["value"])
                speedup["%s, %d particles" % (code, n)] = {
                    "ranks": "%d -> %d" % (r0, r1), "speed-up": fig(s, "1"),
                    "parallel efficiency": fig(s * r0 / r1, "1")}
    check = {}
    for n in sizes:
        for ranks in ranks_list:
            a, b = final[(n, ranks, "demFoam")], final[(n, ranks, "LIGGGHTS")]
            try:
                ka = a["kinetic energy (translational + rotational) at the end"]["value"]
                kb = (b["translational kinetic energy at the end"]["value"]
                      + b["rotational kinetic energy at the end"]["value"])
            except KeyError:
                continue
            check["%d particles, %d ranks" % (n, ranks)] = {
                "demFoam kinetic energy": fig(ka, "J"), "LIGGGHTS kinetic energy": fig(kb, "J"),
                "relative difference": fig((ka - kb) / kb, "1"),
                "particles at the end (demFoam, LIGGGHTS)": [a.get("particles at the end"),
                                                             b.get("atoms at the end")]}
    goal = {k: {"ratio": v["value"], "at least 2": v["value"] >= 2.0}
            for k, v in ratios.items()}

    warnings = ["%s, %d particles, %d ranks, repetition %d: long run not slower than "
                "the short one (timing below resolution: use more steps or particles)"
                % (r["code"], r["particles"], r["ranks"], r["repetition"])
                for r in runs if r["particle-steps per second"]["value"] <= 0]
    not_run = [m for m in FULL["sizes"] if m not in sizes] if full else []
    report = {
        "benchmark": "dem-vs-liggghts: demFoam (this project's soft-sphere DEM, DEM only) "
                     "vs Debian's LIGGGHTS 3.8, the same settling bed",
        "configuration": "full" if full else tag,
        "not run": ({"sizes": not_run, "reason": "left out of this invocation "
                     "(--sizes); the full configuration includes them"} if not_run else None),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(load_before),
        "speed of each core": core_speed or "not measured (no taskset, or no 1-rank runs)",
        "project commit": git_commit(),
        "binaries": {"demFoam": fc.project_path(shutil.which("demFoam")),
                     "LIGGGHTS": fc.project_path(shutil.which(liggghts_binary())),
                     "LIGGGHTS Debian package version": liggghts_version()},
        "case": {
            "sizes": {str(n): {"particles": n, "box": fig(list(setups[n]["L"]), "m (Lx Ly Lz)"),
                               "lattice": "%d x %d x %d sites (x y z), %d occupied" % (
                                   setups[n]["lattice"], NLAYERS, setups[n]["lattice"], n),
                               "demFoam mesh (domain only)": list(setups[n]["cells"])}
                      for n in sizes},
            "boundaries": "x and z periodic; walls at y = 0 and y = Ly (demFoam: domain "
                          "bounds; LIGGGHTS: fix wall/gran yplane at -Dc/2 and Ly + Dc/2)",
            "diameter": {"demFoam": fig(D, "m"), "force range Delta_c": fig(DC, "m"),
                         "LIGGGHTS (= D + Delta_c, same contact distance)": fig(DL, "m")},
            "density": {"demFoam": fig(RHO, "kg/m^3"),
                        "LIGGGHTS (same mass)": fig(RHO_L, "kg/m^3")},
            "particle mass": fig(MASS, "kg"),
            "gravity": fig([0, -G, 0], "m/s^2 (no buoyancy: demFoam buoyancy no, rhoF 0)"),
            "normal stiffness k_n": fig(KN, "N/m (17000 W/D; demFoam kn, LIGGGHTS kn "
                                            "of hooke/stiffness, all type pairs)"),
            "restitution": EPS,
            "normal dashpot c_n particle-particle (m_eff = m/2)": fig(CN_PP, "kg/s"),
            "normal dashpot c_n particle-wall (m_eff = m)": fig(CN_PW, "kg/s"),
        "LIGGGHTS gamman = c_n / m_eff (pp, pw)": fig([CN_PP / (MASS / 2), CN_PW / MASS],
                                                      "1/s"),
            "tangential dashpot c_t": "= c_n of the pair (demFoam default; LIGGGHTS "
                                      "gammat = gamman)",
            "friction coefficient": MU,
            "binary contact duration particle-particle": fig(contact_time(MASS / 2, CN_PP), "s"),
            "DEM time step": fig(DT, "s"),
            "DEM steps per particle-particle contact": contact_time(MASS / 2, CN_PP) / DT,
            "demFoam nSubSteps / deltaT": "%d / %g s" % (NSUB, NSUB * DT),
            "neighbour skin": fig(SKIN, "m (demFoam: D/10 built in, lists rebuilt when a "
                                        "particle moved half the skin (and before a state "
                                        "is written, never during these runs); LIGGGHTS: "
                                        "neighbor 0.1 bin, neigh_modify delay 0 every 1 "
                                        "check yes)"),
            "initial positions": "one file for both (demFoam initialParticles file, "
                                 "LIGGGHTS read_data): jittered cubic lattice, spacing %g, "
                                 "jitter +-%g per axis, %d layers from y = %g, random "
                                 "occupied sites (seed %d + N); at rest; solid fraction "
                                 "of the spheres D in the lattice %.3f; no initial contact"
                                 % (S, J, NLAYERS, Y0, SEED,
                                    math.pi / 6 * D ** 3 / S ** 3),
            "steps of long runs": steps, "steps of short runs": short,
            "decomposition": "2 ranks split in x (demFoam decomposePar simple (2 1 1); "
                             "LIGGGHTS processors 2 1 1); 1 rank without mpirun, "
                             "pinned to core 0 (taskset -c 0); 2 ranks: mpirun's "
                             "binding, rank r on core r",
            "output": "none during the runs (demFoam writeInterval 1e8 steps, its one-line "
                      "cloud summary once per step of %d substeps; LIGGGHTS thermo 1e8, no "
                      "dump)" % NSUB,
        },
        "contact laws": {
            "demFoam": "linearSpringDashpot: forceRange %g, kn %r, epsD %g, muC %g "
                       "(c_n per pair from epsD and m_eff; c_t = c_n); velocity Verlet with "
                       "a dashpot limiter for under-resolved contacts" % (DC, KN, EPS, MU),
            "LIGGGHTS": "pair_style gran model hooke/stiffness tangential no_history "
                        "(absolute_damping off: damping = m_eff gamman); fix property/global "
                        "kn, kt (unused by no_history), gamman = c_n/m_eff, gammat = gamman, "
                        "coefficientFriction "
                        "peratomtypepair (type 1 particles, type 2 walls); fix wall/gran "
                        "same model, primitive type 2; fix nve/sphere",
            "why tangential no_history": "demFoam's tangential force is purely viscous "
                                         "(-c_t u_t capped by mu |F_n|), which is exactly "
                                         "no_history; 'history' adds a tangential spring",
            "remaining differences": "LIGGGHTS's moment of inertia uses its diameter "
                                     "D + Delta_c (1.21x ours) and its lever arm is the "
                                     "contact point; demFoam scales dashpots that are "
                                     "too stiff for the step (src/dem/README.md) and "
                                     "weights the force of contacts beginning or ending "
                                     "within a substep",
        },
        "timing method": (
            "wall clock (Python time.monotonic) of the whole process (mpirun for 2 "
            "ranks); particle-steps per second = N (%d - %d) / (wall of the %d-step run - "
            "wall of the %d-step run), both from the same initial state, removing "
            "start-up; median over %d repetitions; runs interleaved (repetition, size, "
            "ranks, code); each run also records its CPU time (all ranks; a wall time "
            "well above cpu / ranks means the machine was busy)"
            % (steps, short, steps, short, reps)),
        "baseline": BASELINE,
        "MPI transport": "2 ranks on one machine, Open MPI's shared-memory transport "
                         "(btl vader). demFoam sets %s=none unless it is set (copies "
                         "through the shared segment instead of the single copy by "
                         "process_vm_readv, platformTuning.H). LIGGGHTS runs with the same "
                         "setting ('LIGGGHTS') and with Open MPI's default ('%s'); the "
                         "faster of the two (median) is the baseline of each configuration"
                         % (TRANSPORT, LIGGGHTS_DEFAULT_MPI),
        "baseline LIGGGHTS run of each configuration": baseline_code,
        "results": results,
        "ratio demFoam / LIGGGHTS, particle-steps per second": ratios,
        "ratio of the best repetitions (for information)": best,
        "ratio of the two runs of each repetition (for information)": paired,
        "goal: demFoam >= 2 x LIGGGHTS per core": goal,
        "parallel speed-up": speedup,
        "same dynamics check (end of the last long run, total kinetic energy)": check,
        "warnings": warnings,
        "runs": runs,
        "work folder": os.path.relpath(BENCH_WORK, fc.PROJECT),
        "benchmark wall time": fig(round(time.monotonic() - t_start, 1), "s"),
    }
    write_json(output, report)

    print("\n%-9s %8s %5s %16s %16s" % ("code", "N", "ranks", "p-steps/s", "p-steps/s/core"))
    for code in CODES + (LIGGGHTS_DEFAULT_MPI,):
        for n in sizes:
            for ranks in ranks_list:
                r = results[code].get("%d particles, %d ranks" % (n, ranks))
                if r:
                    print("%-9s %8d %5d %16.4g %16.4g" % (
                        code if code in CODES else "LIGGGHTS (Open MPI default)", n, ranks,
                        r["particle-steps per second"]["value"],
                        r["particle-steps per second per core"]["value"]))
    for k, v in ratios.items():
        print("demFoam/LIGGGHTS %s: %.3f (best repetitions %.3f, median of the "
              "repetitions' ratios %.3f)"
              % (k, v["value"], best[k]["value"], paired[k]["median"]["value"]))
    print("written %s (%.0f s)" % (os.path.relpath(output, fc.PROJECT),
                                   time.monotonic() - t_start))


if __name__ == "__main__":
    main()
