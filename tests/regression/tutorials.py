# SPDX-License-Identifier: GPL-3.0-or-later
"""The tutorials in test mode and their key numbers, for test_tutorials.py
(compares) and update (rewrites references.json).

Each tutorial is copied (its git-tracked files) to tests/work/regression/
and run through its own Allrun: the paper cases (LC1, LC2, TO1) with
-test; the others, which have no test mode, with a shorter endTime (and
channel180's own -cells option, bedSettle with fewer particles) and their
validate replaced by a no-op, since their validations need the full runs
(tests/tutorials/test_LC1channel.py runs LC1channel in full)."""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import time

from testlib import foamcase as fc  # noqa: E402

TUTORIALS = os.path.join(fc.PROJECT, "tutorials")
WORK = os.path.join(fc.WORK, "regression")
REFERENCES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "references.json")

# Relative tolerances (abs: absolute, in the quantity's unit), and why
TOLERANCES = {
    "flow rate": (1e-9, "held by the flow-rate controller to round-off at every step"),
    "driving gradient": (1e-6, "serial runs are bit-identical here (FFTW_ESTIMATE plans); 1e-6 "
                         "leaves room for another CPU's vector and FMA paths over tens of "
                         "steps, while a change of the method moves it by 1e-3 or more"),
    "particles": (0, "a count: exact"),
    "bed height": (2e-3, "the settle is chaotic: another CPU's round-off can move single "
                   "particles; 0.2% of these beds is 0.005 D, a twentieth of a cell"),
    "particle flux": (0.05, "a sum of a few particles' velocities early in the release, "
                      "sensitive to the settled positions; 5% still catches a changed "
                      "force, substep count or contact law (factors, not percents)"),
    "forcing residual": (0.05, "the largest |U_d - U| after the forcing passes: a pass more "
                         "or less, or another kernel, changes it by 30% or more"),
    "settle time": (0.05, "the time the settle criterion stops at: chaotic like the bed"),
}
PHYSICS_KEY = "physics"   # the paper cases' physics checks among their numbers
FLUX_FLOOR = 1e-6   # fluxes below this (in D u_b) are compared as zero
# LC1 restarted from the write before the last against the uninterrupted
# run, U relative to its largest value: a restart takes the same steps to
# the last bit (adjustable time step included), so nothing may differ
RESTART_TOL = 0.0

# Physics checks of the paper cases' test modes: each figure within bounds
# around its value of the committed code, set from that value and a margin
# that no round-off crosses and a change of the physics does.  They are
# edited here by hand, with the reason, never by update.
PHYSICS_MARGINS = {
    "bedload over the law": (0.25, "relative: <q_p> over 1.66 Theta^3.08 (LC) or Wong & "
                             "Parker's 4.93 (Theta - 0.047)^1.6 (TO1); the flux's 5% and "
                             "Theta's 1e-6 of reproduction move it by less than 10%, one "
                             "forcing pass less by up to 23%, the forcing without retraction "
                             "by -58% (LC2) and -31% (TO1), frictionless contacts or the "
                             "clipped fitted stress by factors"),
    "Shields number": (0.1, "relative: Theta over the report's window; one forcing pass less "
                       "moves it by 1-6%, the forcing without retraction by 30% or more, the "
                       "fitted stress line instead of the momentum balance by factors"),
    "bed height": (0.1, "absolute, in D: h_b at the end; frictionless contacts lower it by "
                   "0.15-0.4 D, one particle fewer by 0.27 D; another random bed of the same "
                   "particles (seeds 2, 3) moves it by 0.05-0.2 D"),
    "bed height change": (0.01, "absolute, in D: h_b at the end minus at the start, "
                          "0.005-0.007 D here; the beds of seeds 2 and 3 move by -0.002 to "
                          "0.022 D, LC2's bed of nearly neutral particles (rhoP 1.05 in the "
                          "coupled stage) by 0.020 D"),
    "momentum balance": (1e-12, "relative: Theta and u_tau against G h_f - tau_top from "
                         "drivingForce.dat, bedHeight.dat and the written U (the top wall's "
                         "stress); they agree to 3e-14 (the files' 15 digits)"),
}
PHYSICS = {
    "LC1": {"bedload over the law": 11.02, "Shields number": 0.08733, "bed height": 2.3936,
            "bed height change": 0.0050},
    "LC2": {"bedload over the law": 7.34, "Shields number": 0.1166, "bed height": 2.3951,
            "bed height change": 0.0064},
    "TO1": {"bedload over the law": 0.1087, "Shields number": 0.1779, "bed height": 2.4586,
            "bed height change": 0.0074},
}


def copy(name, group):
    """The tutorial's tracked files in WORK/name (the paper cases with
    paperCases beside them); returns the copy's path."""
    src = os.path.join(TUTORIALS, group, name)
    dst = os.path.join(WORK, name)
    fc.copy_tutorial(src, dst)
    if group == "ibmDemFoam" and name in ("LC1", "LC2", "TO1"):
        fc.copy_tutorial(os.path.join(TUTORIALS, group, "paperCases"),
                         os.path.join(WORK, "paperCases"))
    return dst


def tracked(name, group="ibmDemFoam"):
    """The relative paths of the tutorial's tracked files, sorted (as
    fc.case_tree gives them)."""
    r = subprocess.run(["git", "ls-files", "."], cwd=os.path.join(TUTORIALS, group, name),
                       stdout=subprocess.PIPE, text=True)
    return sorted(r.stdout.split())


def set_entry(case, rel, keyword, value):
    """Set the first entry 'keyword value;' of a dictionary file."""
    path = os.path.join(case, rel)
    text, n = re.subn(r"(?m)^(\s*%s\s+)[^;]*;" % keyword, r"\g<1>%s;" % value,
                      open(path).read(), count=1)
    if n != 1:
        raise RuntimeError("no entry %s in %s" % (keyword, path))
    with open(path, "w") as f:
        f.write(text)


def no_validate(case):
    with open(os.path.join(case, "validate"), "w") as f:
        f.write("#!/bin/sh\nexit 0\n")
    os.chmod(os.path.join(case, "validate"), 0o755)


def allrun(case, args=()):
    start = time.time()
    env = dict(os.environ, IBMDEM_PROJECT_DIR=fc.PROJECT)
    proc = subprocess.run(["./Allrun"] + list(args), cwd=case, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(case, "log.regression"), "w") as f:
        f.write(proc.stdout)
    return proc.returncode, proc.stdout, time.time() - start


def driving(case):
    """The row of the latest time over every start-time folder of the
    driving force: (gradient_x, bulk velocity_x)."""
    rows = [l.split() for f in glob.glob(os.path.join(case, "postProcessing", "drivingForce",
                                                      "*", "drivingForce.dat"))
            for l in open(f) if l[0] != "#"]
    last = max(rows, key=lambda r: float(r[0]))
    return float(last[1]), float(last[4])


def series_rows(case, t):
    """{series file: (its lines of time t, all its lines)} under
    postProcessing."""
    out = {}
    for f in sorted(glob.glob(os.path.join(case, "postProcessing", "*", "*", "*.dat"))):
        lines = open(f).readlines()
        at = [l for l in lines if l[0] != "#" and l.split()
              and abs(float(l.split()[0]) - t) <= 1e-9 * max(1.0, t)]
        out[os.path.relpath(f, case)] = (at, lines)
    return out


def restart(name):
    """Remove the last written time of the paper case's finished test run,
    and its rows of every postProcessing series (as a run stopped before
    that write), and run Allrun -test again: (the stages it ran, the largest
    difference of U at that time between the rerun and the first run
    relative to the largest |U| (None if the rerun failed), the steps of the
    first run and of the rerun, the series whose rows at that time the rerun
    wrote otherwise)."""
    case = os.path.join(WORK, name)
    times = [d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and float(d) > 0]
    last = max(times, key=float)
    before = flat(fc.read_internal(case, last, "U"))
    rows = series_rows(case, float(last))
    for f, (at, lines) in rows.items():
        with open(os.path.join(case, f), "w") as out:
            out.writelines(l for l in lines if l not in at)
    shutil.rmtree(os.path.join(case, last))
    log = os.path.join(case, "log.ibmDemFoam-coupled")
    steps = lambda: len(re.findall(r"(?m)^Courant number max", open(log).read()))
    first = steps()
    rc, out, wall = allrun(case, ["-test"])
    dU = None
    if rc == 0 and os.path.isdir(os.path.join(case, last)):
        after = flat(fc.read_internal(case, last, "U"))
        dU = max(abs(a - b) for a, b in zip(before, after)) / max(abs(b) for b in before)
    # the rerun writes its rows under postProcessing/<name>/<its start time>/
    by_series = lambda rows: {(f.split(os.sep)[1], os.path.basename(f)): at
                              for f, (at, _) in rows.items() if at}
    ref, again = by_series(rows), by_series(series_rows(case, float(last)))
    differ = sorted("%s/%s" % k for k in ref if again.get(k) != ref[k])
    return re.findall(r"(?m)^Running (\S+)", out), dU, first, steps() - first, differ


def flat(field):
    return [c for v in field for c in (v if isinstance(v, tuple) else (v,))]


def case_parameters(case, scale="test"):
    """nParticles and Ga of the case's caseParameters (its scale block)."""
    text = open(os.path.join(case, "caseParameters")).read()
    block = re.search(r"(?ms)^%s\s*\{(.*?)\}" % scale, text).group(1)
    return (int(re.search(r"nParticles\s+(\d+)", block).group(1)),
            float(re.search(r"(?m)^Ga\s+(\S+);", text).group(1)))


def rows_of(case, name, file):
    """{time: row} of postProcessing/<name>/*/<file>.dat."""
    out = {}
    for f in glob.glob(os.path.join(case, "postProcessing", name, "*", file + ".dat")):
        for l in open(f):
            if l[0] != "#" and l.strip():
                r = [float(v) for v in l.split()]
                out[r[0]] = r
    return out


def at(rows, t):
    """The row of time t (to 1e-9 of it)."""
    return next(r for tr, r in rows.items() if abs(tr - t) <= 1e-9 * max(1.0, abs(t)))


def balance(case, t0, Ga):
    """The bed shear stress of the streamwise momentum balance above the bed,
    from files that bedFlowParameters does not write: G of drivingForce.dat
    (the step average at the write time), h_b of bedHeight.dat, the top
    wall's stress nu <u>_N/(dy/2) from the written U (0 at a free-slip top).
    Returns ({time: tau_b} for the writes from t0, u_g)."""
    geo = dict(re.findall(r"(?m)^(\w+)\s+(\S+);", open(os.path.join(case, "system",
                                                                       "geometry")).read()))
    nx, ny, nz = (int(geo[k]) for k in ("nx", "ny", "nz"))
    Ly = float(geo["Ly"])
    nu = float(re.search(r"(?m)^nu\s.*\]\s*(\S+);",
                         open(os.path.join(case, "constant", "transportProperties")).read()).group(1))
    drive, bed = rows_of(case, "drivingForce", "drivingForce"), rows_of(case, "bed", "bedHeight")
    dirs = {float(d): d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d)}
    out = {}
    for t in sorted(bed):
        if t < t0 - 1e-9:
            continue
        top = 0.0
        if geo["topType"] == "wall":
            U = fc.read_internal(case, dirs[next(d for d in dirs if abs(d - t) <= 1e-9)], "U")
            uN = sum(U[c][0] for c in range(len(U)) if (c // nx) % ny == ny - 1) / (nx * nz)
            top = nu * uN / (0.5 * Ly / ny)
        out[t] = at(drive, t)[1] * (Ly - at(bed, t)[1]) - top
    return out, Ga * nu    # D = 1


def physics(name, case, report):
    """[(figure, value, low, high)] of the paper case's physics checks."""
    nParticles, Ga = case_parameters(case)
    checks = []
    for key, value in (("bedload over the law", report["ratio to the reference"]),
                       ("Shields number", report["Shields number Theta (bedFlowParameters)"])):
        c, m = PHYSICS[name][key], PHYSICS_MARGINS[key][0]
        checks.append((key, value, c * (1 - m), c * (1 + m)))
    hb = report["bed height h_b [D]"]
    c, m = PHYSICS[name]["bed height"], PHYSICS_MARGINS["bed height"][0]
    checks.append(("bed height h_b [D]", hb["end"], c - m, c + m))
    c, m = PHYSICS[name]["bed height change"], PHYSICS_MARGINS["bed height change"][0]
    checks.append(("bed height change [D]", hb["end"] - hb["start"], c - m, c + m))
    p = report["particles"]
    checks.append(("particles at the start (caseParameters: %d)" % nParticles,
                   p["at the start"], nParticles, nParticles))
    checks.append(("particles at the end", p["at the end"], nParticles, nParticles))
    # Theta over the report's window and u_tau at the last write against the
    # momentum balance of the driving gradient
    tau, ug = balance(case, report["averages from t [D/u_b]"], Ga)
    m = PHYSICS_MARGINS["momentum balance"][0]
    theta = sum(tau.values()) / len(tau) / ug ** 2
    checks.append(("Shields number / (G h_f - tau_top)/u_g^2 (%d writes)" % len(tau),
                   report["Shields number Theta (bedFlowParameters)"] / theta, 1 - m, 1 + m))
    flow = rows_of(case, "flow", "flowParameters")
    last = max(tau)
    checks.append(("u_tau / sqrt(G h_f - tau_top) at t = %g" % last,
                   at(flow, last)[5] / math.sqrt(tau[last]) if tau[last] > 0 else None,
                   1 - m, 1 + m))
    return checks


def paper(name):
    def run():
        case = copy(name, "ibmDemFoam")
        rc, out, wall = allrun(case, ["-test"])
        if rc:
            return None, out, wall
        r = json.load(open(os.path.join(case, "report.json")))
        g, ub = driving(case)
        return {"driving gradient": g, "flow rate": ub,
                "particles": r["particles"]["at the end"],
                "bed height": r["bed height h_b [D]"]["end"],
                "particle flux": r["particle flux <q_p> [D u_b]"],
                "forcing residual": r["forcing residual max |U_d - U| / u_b (largest, last)"][0],
                "plots": len(glob.glob(os.path.join(case, "plots", "*.png"))),
                PHYSICS_KEY: physics(name, case, r)}, out, wall
    return run


def fluid(name, endTime, args=()):
    def run():
        case = copy(name, "ibmDemFoam")
        set_entry(case, "system/controlDict", "endTime", endTime)
        no_validate(case)
        rc, out, wall = allrun(case, args)
        if rc:
            return None, out, wall
        g, ub = driving(case)
        return {"driving gradient": g, "flow rate": ub}, out, wall
    return run


def bed_settle():
    case = copy("bedSettle", "demFoam")
    set_entry(case, "constant/particlesProperties", "nParticles", 1000)
    set_entry(case, "constant/particlesProperties", "boxMax", "(38.4 20 12.8)")
    no_validate(case)
    rc, out, wall = allrun(case)
    if rc:
        return None, out, wall
    settled = re.findall(r"settle: settled at time (\S+)", open(os.path.join(case, "log.demFoam")).read())
    rows = [l.split() for f in sorted(glob.glob(os.path.join(case, "postProcessing", "bed", "*",
                                                             "bedHeight.dat")))
            for l in open(f) if l[0] != "#"]
    d = [l for l in open(os.path.join(case, "0", "lagrangian", "particles", "d"))]
    n = int(next(l for l in d if re.match(r"^\d+", l.strip())).split("{")[0].split("(")[0])
    return {"particles": n, "bed height": float(rows[-1][1]),
            "settle time": float(settled[0]) if settled else -1.0}, out, wall


RUNS = [
    ("LC1channel", fluid("LC1channel", 2)),
    ("channel180", fluid("channel180", 3, ["-cells", "32 32 32"])),
    ("channel180open", fluid("channel180open", 3, ["-cells", "32 16 32"])),
    ("bedSettle", bed_settle),
    ("LC1", paper("LC1")),
    ("LC2", paper("LC2")),
    ("TO1", paper("TO1")),
]


def selection(names):
    """The tutorials named (all when none is): a name that is not a
    tutorial's, or a selection of none, is an error (SystemExit naming the
    tutorials)."""
    known = [n for n, _ in RUNS]
    unknown = [n for n in names if n not in known]
    chosen = [n for n in known if not names or n in names]
    if unknown or not chosen:
        raise SystemExit("no tutorial %s: the tutorials are %s" % (
            " ".join(unknown) or "selected", " ".join(known)))
    return chosen


def run_all(names=()):
    """{name: (numbers or None, output, wall time)} of the tutorials
    selected (selection())."""
    chosen = selection(names)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return {name: run() for name, run in RUNS if name in chosen}


def reproduced(numbers):
    """The numbers compared exactly with references.json (not the physics)."""
    return {k: v for k, v in numbers.items() if k != PHYSICS_KEY}


def check_physics(name, numbers):
    """[(ok, message)] of the paper case's physics checks."""
    out = []
    for figure, value, lo, hi in numbers.get(PHYSICS_KEY, []):
        ok = value is not None and lo <= value <= hi
        out.append((ok, "physics: %s %s = %s in [%.15g, %.15g]" % (
            name, figure, "%.15g" % value if value is not None else "-", lo, hi)))
    return out


def compare(name, key, ours, ref):
    """None when ours matches ref within the key's tolerance, else a message."""
    if key == "plots":
        return None if ours == ref else "%d plots, reference %d" % (ours, ref)
    tol = TOLERANCES[key][0]
    if key == "particle flux" and abs(ref) < FLUX_FLOOR and abs(ours) < FLUX_FLOOR:
        return None
    err = abs(ours - ref) / abs(ref) if ref else abs(ours)
    if err <= tol:
        return None
    return ("the numbers changed: %s %s = %.10g, reference %.10g (relative difference %.3g > %g);"
            " look at what moved it, and record a deliberate change with tests/regression/update"
            " --reason" % (name, key, ours, ref, err, tol))
