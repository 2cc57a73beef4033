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
FLUX_FLOOR = 1e-6   # fluxes below this (in D u_b) are compared as zero
# LC1 restarted from the write before the last against the uninterrupted
# run, U relative to its largest value: 5.3e-14 in every run (serial, 17
# digits written, adjustable time step with times of 8 digits), not 0
RESTART_TOL = 1e-12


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


def restart(name):
    """Remove the last written time of the paper case's finished test run
    and run Allrun -test again: (the stages it ran, the largest difference
    of U at that time between the rerun and the first run relative to the
    largest |U| (None if the rerun failed), the steps of the first run and
    of the rerun)."""
    case = os.path.join(WORK, name)
    times = [d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and float(d) > 0]
    last = max(times, key=float)
    before = flat(fc.read_internal(case, last, "U"))
    shutil.rmtree(os.path.join(case, last))
    log = os.path.join(case, "log.ibmDemFoam-coupled")
    steps = lambda: len(re.findall(r"(?m)^Courant number max", open(log).read()))
    first = steps()
    rc, out, wall = allrun(case, ["-test"])
    dU = None
    if rc == 0 and os.path.isdir(os.path.join(case, last)):
        after = flat(fc.read_internal(case, last, "U"))
        dU = max(abs(a - b) for a, b in zip(before, after)) / max(abs(b) for b in before)
    return re.findall(r"(?m)^Running (\S+)", out), dU, first, steps() - first


def flat(field):
    return [c for v in field for c in (v if isinstance(v, tuple) else (v,))]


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
                "plots": len(glob.glob(os.path.join(case, "plots", "*.png")))}, out, wall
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


def run_all(names=None):
    """{name: (numbers or None, output, wall time)} of every tutorial."""
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    return {name: run() for name, run in RUNS if not names or name in names}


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
    return "%s %s = %.10g, reference %.10g (relative difference %.3g > %g)" % (
        name, key, ours, ref, err, tol)
