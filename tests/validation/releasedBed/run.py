#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Hard case of issue 12: the bed of tests/validation/fixedBed (188 spheres
settled by demFoam at D/dx = 10, density ratio 2.5, the paper's contact
parameters) released under the laminar closed-channel flow of LC1 (Re_b =
700 over the fluid above the bed) in 64 x 174 x 64 cells: 1000 coupled steps
at CFL 0.5 on one core.  Records: no blow-up, every particle kept, the flow
rate held, the largest particle speed and overlap, how often the dashpot
limiter acted, the step time by part.  Writes tests/results/released-bed.json
and checks the figures against BOUNDS (README): exit 1 outside one, when a
particle was lost or the run stopped.

    python3 tests/validation/releasedBed/run.py [--steps N] [--reuse]

--reuse reports on the finished run in tests/work/releasedBed-full.
--quick: 36 spheres in 32 x 100 x 32 cells, 100 steps (seconds), against
QUICK_BOUNDS; case in tests/work/quick-releasedBed, no results file.
"""
import argparse
import json
import os
import re
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

n = (64, 174, 64)
# (figure, bound) of the run of 1000 steps, about 10 times the figures
# (|u| 1.496, 7.5e-13, overlap 0.0066 Delta_c, particles 0.0056 u_b)
BOUNDS = (("largest |u| of the fluid at the end / u_b", 1.6),
          ("largest deviation of the bulk velocity from its target (relative)", 1e-11),
          ("largest overlap / Delta_c over the run", 0.07),
          ("largest particle velocity component at the end / u_b", 0.06))
QUICK = dict(n=(32, 100, 32), particles=36, steps=100)
# quick: |u| 1.49, 2.8e-14, overlap 0.0074 Delta_c, particles 0.0135 u_b; each
# bound below the figure of a defect (--wrong, README): the flow 10% fast
# (|u| 1.588), the flow rate 1e-9 off, contacts 100 times softer (overlap
# 0.528 Delta_c, particles 0.049 u_b), density ratio 1.05 (particles 0.0285 u_b)
QUICK_BOUNDS = ((BOUNDS[0][0], 1.55), (BOUNDS[1][0], 1e-12), BOUNDS[2],
                (BOUNDS[3][0], 0.025))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--reuse", action="store_true",
                    help="report on the finished run in tests/work/releasedBed-full")
    ap.add_argument("--quick", action="store_true",
                    help="36 spheres, 32 x 100 x 32 cells, 100 steps; no results file")
    ap.add_argument("--wrong", choices=sorted(ic.BED_DEFECTS),
                    help="with --quick: a deliberate defect (testlib.ibmcase.BED_DEFECTS)")
    a = ap.parse_args()
    if a.wrong and not a.quick:
        ap.error("--wrong runs with --quick only")
    global n
    steps, particles, name = a.steps, 188, "releasedBed-full"
    if a.quick:
        n, particles, steps, name = QUICK["n"], QUICK["particles"], QUICK["steps"], "quick-releasedBed"
    if a.reuse:
        case = os.path.join(HERE, "..", "..", "work", "releasedBed-full")
        L = tuple(x * 0.1 for x in n)
        d = ic.read_cloud_field(case, "0", "d")
        hb = ic.bed_profile(ic.read_cloud_field(case, "0", "centre"), d, L, 0.1)[1]
        info = {"bed height / D": hb, "fluid height 2H / D": L[1] - hb,
                "Ubar (whole box)": (L[1] - hb) / L[1], "particles": len(d), "D/dx": 10,
                "cells": n[0] * n[1] * n[2]}
        log = open(os.path.join(case, "log.ibmDemFoam")).read()
        wall = float(re.findall(r"ClockTime = (\S+) s", log)[-1])
    else:
        case, info, L = ic.fixed_bed_case(name, n, 1.0, particles, steps=steps)
        ic.release_bed(case)
        if a.wrong:
            print("defect: %s" % ic.bed_defect(case, a.wrong), flush=True)
        start = time.time()
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        wall = time.time() - start
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    umax = max(max(abs(c) for c in u) for u in U)
    ub = [float(l.split()[4]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    S = ic.cloud_state(case, t)
    x0 = dict(zip(ic.read_cloud_field(case, "0", "id"), ic.read_cloud_field(case, "0", "centre")))
    speeds = [max(abs(c) for c in s[1]) for s in S.values()]
    # x and z are periodic: a sphere that left through one side is back at the other
    moved = max(max(abs(d) for d in fc.nearest_image(x0[i], S[i][0], L)) for i in S)
    overlap = max(fc.log_values(case, "ibmDemFoam", r"max overlap/Delta_c (\S+)"))
    limited = fc.log_values(case, "ibmDemFoam", r"DEM dashpots: limited in (\d+) of")
    contacts = fc.log_values(case, "ibmDemFoam", r"limited in \d+ of (\d+) contacts")
    parts, ns = ic.step_parts(case)
    total = sum(parts.values())
    result = {
        "name": "released-bed",
        "what": "bed settled by demFoam, released (mode coupled) under the laminar channel "
                "flow of LC1, D/dx = 10, closed channel, explicit viscous terms, CFL 0.5, "
                "roma3, nPasses 2, retraction 0.3, virtualMass 1, nSubSteps auto",
        "reference": "goals of issue 12: no blow-up over 1000 steps, every particle kept",
        "command": "python3 tests/validation/releasedBed/run.py",
        "machine": benchutil.machine(),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "grid": list(n), "steps": len(ub), "cores": 1, "wall time [s]": wall,
        "bed": info,
        "particles at the start": len(x0), "particles at the end": len(S),
        "largest |u| of the fluid at the end / u_b": umax,
        "largest deviation of the bulk velocity from its target (relative)":
            max(abs(u / info["Ubar (whole box)"] - 1) for u in ub),
        "largest particle velocity component at the end / u_b": max(speeds),
        "largest displacement of a particle / D": moved,
        "largest overlap / Delta_c over the run": overlap,
        "contacts with dashpots limited, share over the run":
            sum(limited) / max(1.0, sum(contacts)),
        "wall time per cell-step [ns]": ns,
        "step time by part [s]": parts,
        "step time by part [%]": {k: 100 * v / total for k, v in parts.items()},
    }
    check = vd.Bounds("released bed" + (" (quick)" if a.quick else ""))
    check.that(result["particles at the end"] == result["particles at the start"],
               "every particle kept (%d of %d)" % (result["particles at the end"],
                                                    result["particles at the start"]))
    for key, high in (QUICK_BOUNDS if a.quick else BOUNDS):
        check.within(key, result[key], 0.0, high, "%.4g")
    result["bounds"] = check.rows
    if a.quick:
        check.done()
    with open(os.path.join(HERE, "..", "..", "results", "released-bed.json"), "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(result, indent=1))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
