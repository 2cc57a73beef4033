"""Cost of the bed analysis against a fluid step (a benchmark, not a test).

The LC1channel tutorial's grid (96 x 67 x 16, D/dx = 1.25) with a bed of
~11000 spheres (D = 1, a cubic packing 12 D high) written as the particle
state: ibmDemFoam runs NSTEPS fixed steps (the seconds per step from the
ExecutionTime of the last steps), then postProcess runs bedInterface,
particleFlux and bedFlowParameters at the last time, against postProcess
without them (the difference is the analysis per write time; median of
REPEAT).  The analysis runs at write times (the default interval), so it
adds analysis/(steps per write x step) to a run; the report gives that
fraction at the tutorial's write interval and the steps per write for which
it is 5%.  Writes tests/results/bed-analysis-cost.json.

    python3 tests/bedAnalysis/bench_cost.py
"""
import os
import re
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import bedcase as bc  # noqa: E402
import benchutil as bu  # noqa: E402
fc = bc.fc

NSTEPS, REPEAT = 40, 3
N, L = (96, 67, 16), (76.8, 53.6, 12.8)
TUTORIAL = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam", "LC1channel")


def set_entry(path, key, value):
    with open(path) as f:
        text = f.read()
    text = re.sub(r"^%s\s+[^;]*;" % key, "%s %s;" % (key, value), text, flags=re.M)
    with open(path, "w") as f:
        f.write(text)


def bed():
    return [dict(x=(i + 0.5, j + 0.5, k + 0.5), d=1.0, U=(0.01 * j, 0, 0))
            for k in range(12) for j in range(12) for i in range(76)]


def functions(on):
    flow = ["channel closed;", "D 1;"]
    funcs = {"bed": ("bedInterface", []), "flux": ("particleFlux", []),
             "flow": ("bedFlowParameters", flow)} if on else {}
    return bc.functions(funcs) if on else "functions {}\n"


def main():
    load = os.getloadavg()
    c = fc.new_case("bed-cost")
    fc.copy_tutorial(TUTORIAL, c)
    os.system("cp -r %s/0.orig %s/0" % (c, c))
    ctrl = os.path.join(c, "system", "controlDict")
    dt = 0.2
    set_entry(ctrl, "adjustTimeStep", "no")
    set_entry(ctrl, "deltaT", repr(dt))
    set_entry(ctrl, "endTime", repr(NSTEPS * dt))
    set_entry(ctrl, "writeInterval", repr(NSTEPS * dt))
    with open(ctrl) as f:
        text = f.read()
    fc.run(c, ["blockMesh"], "blockMesh")
    fc.run(c, ["setLaminarChannelFlow", "-mode", "0.1"], "setLaminarChannelFlow")
    fc.run(c, ["nice", "-n", "10", "ibmDemFoam"], "ibmDemFoam")
    exe = fc.log_values(c, "ibmDemFoam", r"ExecutionTime = ([0-9.eE+-]+) s")
    step = (exe[-1] - exe[9]) / (len(exe) - 10)
    last = fc.latest_time(c)

    fc.write(c, "constant/particlesProperties", bc.CLOUD)
    bc.write_state(c, bed(), N, L, time=last)
    walls = {}
    for on in (False, True):
        with open(ctrl, "w") as f:
            f.write(text + functions(on))
        walls[on] = []
        for r in range(REPEAT):
            os.system("rm -rf %s/postProcessing/bed %s/postProcessing/flux"
                      " %s/postProcessing/flow" % (c, c, c))
            start = time.time()
            fc.run(c, ["nice", "-n", "10", "postProcess", "-time", last], "postProcess")
            walls[on].append(time.time() - start)
    analysis = statistics.median(walls[True]) - statistics.median(walls[False])
    tutorial_steps = 10 / dt     # writeInterval 10 at about this deltaT
    report = {
        "name": "bed-analysis-cost",
        "what": "bedInterface + particleFlux + bedFlowParameters at one write time"
                " against an ibmDemFoam fluid step (cartesian operators, FFT), LC1channel grid",
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "commit": bu.git_commit(),
        "machine": bu.machine(load),
        "cpu flags (vector)": sorted(f for f in bc.dc.cpu_flags()
                                     if f.startswith(("avx", "sse", "fma"))),
        "ranks": 1,
        "resolution": {"cells": list(N), "D/dx": 1.25, "particles": len(bed())},
        "figures": {
            "fluid step": bu.fig(step, "s"),
            "analysis per write time": bu.fig(analysis, "s"),
            "analysis in steps": bu.fig(analysis / step, "steps"),
            "steps per write for 5%": bu.fig(analysis / (0.05 * step), "steps"),
            "added at the tutorial's write interval (%d steps)" % tutorial_steps:
                bu.fig(100 * analysis / (tutorial_steps * step), "%"),
        },
        "baseline": "the fluid step; goal: at most 5% added at the default interval",
        "postProcess wall times (with, without the analysis)": [walls[True], walls[False]],
        "steps": NSTEPS,
    }
    path = os.path.join(fc.PROJECT, "tests", "results", "bed-analysis-cost.json")
    bu.write_json(path, report)
    for k, v in report["figures"].items():
        print("  %s: %.4g %s" % (k, v["value"], v["unit"]))


if __name__ == "__main__":
    main()
