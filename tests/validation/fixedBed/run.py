#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The hard case of issue 11, full: a bed settled by demFoam at D/dx = 10
(the paper's contact parameters), held fixed under the laminar closed-channel
flow of LC1 (Re_b = 2H u_b/nu = 700 over the fluid height 2H above the bed),
in a box of 6.4 D x 17.4 D x 6.4 D (64 x 174 x 64 cells) with 188 spheres: the
markers-to-cells ratio of LC1 (0.083: 79073 spheres of 315 markers in
3072 x 768 x 128 cells).  1000 steps at CFL 0.5 on one core: divergence, the
flow rate, the velocity left inside the spheres, the forcing residual, the
bed's solid fraction and height.  Writes tests/results/fixed-bed.json and
checks the figures against BOUNDS (README): exit 1 outside one or when the
run stopped.

    python3 tests/validation/fixedBed/run.py [--steps N] [--quick]

--quick: 36 spheres in 32 x 100 x 32 cells, 100 steps (seconds), against
QUICK_BOUNDS; case in tests/work/quick-fixedBed, no results file.
"""
import argparse
import json
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

n = (64, 174, 64)
# (figure, bound) of the run of 1000 steps: the goals of the hard case (no
# divergence: |u| within the laminar profile's 1.5 u_b plus a margin; the
# flow rate held; the velocity left inside the spheres well below 1% of u_b)
# at about 10 times the figures (|u| 1.497, 7.5e-13, 7.2e-4, residual 0.0020)
BOUNDS = (("largest |u| at the end / u_b", 1.6),
          ("largest deviation of the bulk velocity from its target (relative)", 1e-11),
          ("velocity inside the spheres, mean / u_b", 0.005),
          ("forcing residual at the last step / u_b", 0.02))
QUICK = dict(n=(32, 100, 32), particles=36, steps=100)
# quick: |u| 1.497, 2.8e-14, 1.43e-3, residual 0.00244; each bound below the
# figure of a defect (--wrong, README): the flow 10% fast (|u| 1.597, inside
# 4.24e-3), the flow rate 1e-9 off, one forcing pass (residual 0.00541)
QUICK_BOUNDS = ((BOUNDS[0][0], 1.55), (BOUNDS[1][0], 1e-12), (BOUNDS[2][0], 0.003),
                (BOUNDS[3][0], 0.004))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--quick", action="store_true",
                    help="36 spheres, 32 x 100 x 32 cells, 100 steps; no results file")
    ap.add_argument("--wrong", choices=sorted(ic.BED_DEFECTS),
                    help="with --quick: a deliberate defect (testlib.ibmcase.BED_DEFECTS)")
    a = ap.parse_args()
    if a.wrong and not a.quick:
        ap.error("--wrong runs with --quick only")
    global n
    steps, particles, name = a.steps, 188, "fixedBed-full"
    if a.quick:
        n, particles, steps, name = QUICK["n"], QUICK["particles"], QUICK["steps"], "quick-fixedBed"
    case, info, L = ic.fixed_bed_case(name, n, 1.0, particles, steps=steps)
    if a.wrong:
        print("defect: %s" % ic.bed_defect(case, a.wrong), flush=True)
    start = time.time()
    out = fc.run(case, ["ibmDemFoam"], "ibmDemFoam").stdout
    wall = time.time() - start
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    umax = max(max(abs(c) for c in u) for u in U)
    ub = [float(l.split()[4]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    res = ic.drag_history(case)
    mean, largest, cells = ic.inner_velocity(case, t, n, L)
    markers = int(fc.log_values(case, "ibmDemFoam", r"Immersed boundaries: (\d+) markers")[-1])
    ns = fc.log_values(case, "ibmDemFoam", r"per cell-step: (\S+) ns")[-1]
    share = fc.log_values(case, "ibmDemFoam", r"immersed-boundary forcing: \S+ s \((\d+)%\)")[-1]
    result = {
        "name": "fixed-bed",
        "what": "bed settled by demFoam, held fixed (holdAll) under the laminar channel flow "
                "of LC1, D/dx = 10, closed channel, explicit viscous terms, CFL 0.5, kernel "
                "roma3, nPasses 2, retraction 0.3",
        "reference": "goals of issue 11: no divergence over 1000 steps, flow rate held, "
                     "velocity inside the particles below 1% of u_b",
        "command": "python3 tests/validation/fixedBed/run.py",
        "machine": benchutil.machine(),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "grid": list(n), "steps": len(ub), "cores": 1, "wall time [s]": wall,
        "bed": info, "markers": markers, "markers per cell": markers / (n[0] * n[1] * n[2]),
        "LC1 markers per cell": 79073 * 315 / (3072 * 768 * 128),
        "largest |u| at the end / u_b": umax,
        "largest deviation of the bulk velocity from its target (relative)":
            max(abs(u / info["Ubar (whole box)"] - 1) for u in ub),
        "velocity inside the spheres, mean / u_b": mean,
        "velocity inside the spheres, largest / u_b": largest,
        "cells inside the spheres": cells,
        "forcing residual max |U_d - U| / u_b, largest over the steps": max(res),
        "forcing residual at the last step / u_b": res[-1],
        "wall time per cell-step [ns]": ns,
        "immersed-boundary share of the step [%]": share,
    }
    check = vd.Bounds("fixed bed" + (" (quick)" if a.quick else ""))
    for key, high in (QUICK_BOUNDS if a.quick else BOUNDS):
        check.within(key, result[key], 0.0, high, "%.4g")
    result["bounds"] = check.rows
    if a.quick:
        check.done()
    with open(os.path.join(HERE, "..", "..", "results", "fixed-bed.json"), "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result, indent=1))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
