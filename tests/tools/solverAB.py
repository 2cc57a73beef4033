#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A/B timing of two builds of the project on one finished case (a
developer's tool: a change that must cost nothing shows a ratio of 1).

    python3 tests/tools/solverAB.py --case DIR --solver ibmDemFoam|demFoam
        [--reps 5] [--keep 0] [--out FILE] NAME=PROJECT NAME=PROJECT

Each PROJECT is a built project folder (its platforms/<WM_OPTIONS>/bin and
lib are put first on PATH and LD_LIBRARY_PATH).  Per repetition and build,
in turn (A B A B ...), the case is copied without its time folders after
--keep and without postProcessing, and the solver runs it again from --keep,
pinned to core 0.  The figure is the solver's own report: ibmDemFoam's wall
time per cell-step, demFoam's DEM time per particle-substep; the median over
the repetitions of each build and the ratio of each build to the first.
--out writes them as JSON (with the machine, the date and the command).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

from testlib import benchutil

FIGURES = {
    "ibmDemFoam": ("wall time per cell-step [ns]", r"per cell-step: (\S+) ns"),
    "demFoam": ("DEM time per particle-substep [ns]",
                r"^DEM timing .*?, ([0-9.eE+-]+) ns per particle-substep"),
}


def is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def fresh_copy(case, keep, dst):
    """The case without its results after time `keep`."""
    if os.path.exists(dst):
        shutil.rmtree(dst)
    skip = lambda d, names: [n for n in names if d == case and (
        n == "postProcessing" or n.startswith("log.")
        or (is_time(n) and float(n) > float(keep) + 1e-12))]
    shutil.copytree(case, dst, ignore=skip, symlinks=True)


def environment(project):
    opts = os.environ.get("WM_OPTIONS", "linux64GccDPInt32Opt")
    bin_, lib = (os.path.join(project, "platforms", opts, d) for d in ("bin", "lib"))
    if not os.path.isdir(bin_):
        raise SystemExit("solverAB.py: %s has no build (%s)" % (project, bin_))
    env = dict(os.environ, IBMDEM_PROJECT_DIR=project,
               PATH=bin_ + ":" + os.environ["PATH"],
               LD_LIBRARY_PATH=lib + ":" + os.environ.get("LD_LIBRARY_PATH", ""))
    return env


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", required=True, help="a finished case to run again")
    ap.add_argument("--solver", required=True, choices=sorted(FIGURES))
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--keep", default="0", help="the time the runs start from")
    ap.add_argument("--work", default=os.path.join("tests", "work", "solverAB"))
    ap.add_argument("--out", help="a JSON file for the figures")
    ap.add_argument("builds", nargs="+", help="NAME=PROJECT (the first is the baseline)")
    args = ap.parse_args()
    if len(args.builds) < 2:
        ap.error("give at least two builds, NAME=PROJECT")
    builds = []
    for b in args.builds:
        name, _, project = b.partition("=")
        if not project:
            ap.error("%s: give NAME=PROJECT" % b)
        builds.append((name, os.path.abspath(project)))
    label, pattern = FIGURES[args.solver]
    case = os.path.abspath(args.case)
    load = os.getloadavg()
    values = {name: [] for name, _ in builds}
    pin = ["taskset", "-c", "0"] if shutil.which("taskset") else []
    for rep in range(args.reps):
        for name, project in builds:
            run = os.path.join(os.path.abspath(args.work), name)
            fresh_copy(case, args.keep, run)
            r = subprocess.run(pin + [args.solver], cwd=run, env=environment(project),
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            found = re.findall(pattern, r.stdout, re.M)
            if r.returncode or not found:
                sys.exit("solverAB.py: %s failed (exit %d), its log:\n%s"
                         % (name, r.returncode, r.stdout[-3000:]))
            values[name].append(float(found[-1]))
            print("rep %d %-6s %s %.2f" % (rep + 1, name, label, values[name][-1]), flush=True)
    base = statistics.median(values[builds[0][0]])
    figures = {name: {"median": statistics.median(v), "runs": v,
                      "ratio to %s" % builds[0][0]: statistics.median(v) / base}
               for name, v in values.items()}
    for name, f in figures.items():
        print("%-6s median %s %.2f, ratio %.4f" % (name, label, f["median"],
                                                  f["ratio to %s" % builds[0][0]]))
    if args.out:
        benchutil.write_json(args.out, {
            "what": "A/B of builds on one case, interleaved, pinned to core 0",
            "case": os.path.relpath(case) if not os.path.relpath(case).startswith("..")
            else os.path.basename(case),
            "solver": args.solver, "figure": label, "repetitions": args.reps,
            "builds": [n for n, _ in builds], "baseline": builds[0][0], "results": figures,
            "command": "python3 tests/tools/solverAB.py --case %s --solver %s --reps %d %s"
                       % (os.path.basename(case), args.solver, args.reps,
                          " ".join(n + "=..." for n, _ in builds)),
            "machine": benchutil.machine(load), "cores": 1,
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())})


if __name__ == "__main__":
    main()
