#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of the immersed boundaries: ns per marker-pass of the forcing
(interpolation and spreading of three components, marker placement and the
exchanges), and the forcing's share of a step, in the fixed-bed case of
tests/validation/fixedBed at D/dx = 10 with LC1's ratio of markers to cells
(64 x 174 x 64 cells, 188 spheres of 315 markers), 1 and 2 ranks; medians of
repeated runs.  Writes tests/results/ibm.json.

    python3 tests/benchmarks/ibm.py [--steps 30] [--repeat 3]
"""
import json
import os
import shutil
import statistics
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402

n = (64, 174, 64)


def options(doc=__doc__):
    return benchutil.options(doc, ("--steps", int, 30, "steps per run"),
                             ("--repeat", int, 3, "runs per configuration (medians)"))


def clean(case):
    for d in os.listdir(case):
        p = os.path.join(case, d)
        try:
            if float(d) > 0:
                shutil.rmtree(p)
        except ValueError:
            if d.startswith("processor") or d == "postProcessing":
                shutil.rmtree(p)


def main():
    opt = options()
    steps, repeat = opt.steps, opt.repeat
    load = os.getloadavg()
    case, info, L = ic.fixed_bed_case("benchmark-ibm", n, 1.0, 188, steps=steps,
                                      decomposition=(2, 1, 1))
    configs = {}
    for rep in range(repeat):
        for ranks in (1, 2):
            clean(case)
            if ranks > 1:
                fc.run(case, ["decomposePar", "-force", "-time", "0"], "decomposePar")
            fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=ranks)
            get = lambda pat: fc.log_values(case, "ibmDemFoam", pat)  # noqa: E731
            rec = {"ns per marker-pass": get(r"    total: (\S+) ns")[-1],
                   "interpolation ns per marker-pass": get(r"interpolation and exchange: (\S+) ns")[-1],
                   "spreading ns per marker-pass": get(r"spreading: (\S+) ns")[-1],
                   "placement ns per marker-pass": get(r"markers and exchange of spheres: (\S+) ns")[-1],
                   "waiting ns per marker-pass": get(r"waiting for other processors' partial sums: (\S+) ns")[-1],
                   "share of the step [%]": get(r"immersed-boundary forcing: \S+ s \((\d+)%\)")[-1],
                   "step [ns per cell-step]": get(r"per cell-step: (\S+) ns")[-1]}
            configs.setdefault(ranks, []).append(rec)
            print(ranks, "rank(s):", rec, flush=True)
    markers = int(fc.log_values(case, "ibmDemFoam", r"Immersed boundaries: (\d+) markers")[-1])
    results = []
    for ranks, recs in configs.items():
        med = {k: statistics.median(r[k] for r in recs) for k in recs[0]}
        results.append({"ranks": ranks,
                        "forcing cost": benchutil.fig(med["ns per marker-pass"], "ns per marker-pass"),
                        "goal": benchutil.fig(100, "ns per marker-pass"),
                        "ratio to the goal": med["ns per marker-pass"] / 100,
                        "interpolation": benchutil.fig(med["interpolation ns per marker-pass"], "ns per marker-pass"),
                        "spreading": benchutil.fig(med["spreading ns per marker-pass"], "ns per marker-pass"),
                        "marker placement": benchutil.fig(med["placement ns per marker-pass"], "ns per marker-pass"),
                        "waiting for the other ranks' partial sums (part of the interpolation)":
                            benchutil.fig(med["waiting ns per marker-pass"], "ns per marker-pass"),
                        "forcing cost without the waits": benchutil.fig(
                            med["ns per marker-pass"] - med["waiting ns per marker-pass"], "ns per marker-pass"),
                        "share of the step": benchutil.fig(med["share of the step [%]"], "%"),
                        "share goal": benchutil.fig(50, "%"),
                        "step": benchutil.fig(med["step [ns per cell-step]"], "ns per cell-step"),
                        "repetitions": recs})
    out = {"name": "ibm",
           "what": "immersed-boundary forcing in the fixed-bed case at D/dx = 10, %d steps per run; "
                   "ns per marker-pass = the forcing's wall time on a processor / (markers "
                   "held there x passes x stages); the share is the forcing's part of the "
                   "step's wall time (log of ibmDemFoam)" % steps,
           "command": "python3 tests/benchmarks/ibm.py --steps %d --repeat %d" % (steps, repeat),
           "grid": list(n), "markers": markers, "markers per cell": markers / (n[0] * n[1] * n[2]),
           "LC1 markers per cell": 79073 * 315 / (3072 * 768 * 128), "bed": info,
           "settings": "kernel roma3, nPasses 2, retraction 0.3, explicit viscous terms, cartesian operators",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "results": results}
    benchutil.write_json(os.path.join(HERE, "..", "results", "ibm.json"), out)
    print("wrote tests/results/ibm.json")


if __name__ == "__main__":
    main()
