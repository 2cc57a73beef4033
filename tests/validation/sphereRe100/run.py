#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A fixed sphere at Re = U D/nu = 100 against Johnson & Patel (1999), Cd =
1.087.  The box is periodic in all directions (the flow through it held at the
bulk velocity U, the volume average over the box, sphere included); its images
and the blockage raise the drag, so the sphere is run in two boxes, 8 D x 4 D x
4 D and 12 D x 6 D x 6 D, at D/dx = 10, for 40 D/U (steady), with markers
retracted by 0.3 dx.  Cd = F/(rho U^2 pi D^2/8) with U the bulk velocity of
the fluid (the flow rate over the cross-section); with the fringe also in
16 D x 8 D x 8 D.  Without a fringe the wake
re-enters the box and the sphere sits in it; with a fringe region in the last
quarter of the box (src/fluid/fringeRegion) the wake is driven back to the
uniform stream before it re-enters.  Writes
tests/results/sphere-re100.json and checks Cd of the largest box (with the
fringe) against BOUND (README; at D/dx 10): exit 1 outside it.

    python3 tests/validation/sphereRe100/run.py [--resolution 10] [--quick]

--quick: D/dx 8, the 8 D x 4 D x 4 D box with the fringe, 20 D/U (seconds),
Cd against QUICK_BOUND; cases in tests/work/quick-*, no results file.
"""
import argparse
import json
import math
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

CD_REF = 1.087
# Cd/Cd_JP - 1 in 16 D x 8 D x 8 D with the fringe at D/dx 10, RK3 convection
# fourthOrder (the default): +2.03% (the confinement; 12 D: +3.96%, 8 D:
# +10.7%; without the fringe -25% and -29%); linear gave +4.3%, +6.3%, +13.2%
BOUND = (0.005, 0.035)
CONVECTION = "fourthOrder"
# quick: +11.30% with RK3 convection fourthOrder (linear: +14.61%; steady: the
# same to 4 digits at 40 D/U)
QUICK = dict(resolution=8, box=(8, 4, 4), T=20.0)
QUICK_BOUND = (0.093, 0.133)


def drag_case(resolution, box, fringe, T=40.0, quick=False):
    D, U = 1.0, 1.0
    nu = U * D / 100
    L = tuple(b * D for b in box)
    n = tuple(int(round(b * resolution)) for b in box)
    h = D / resolution
    # The bulk velocity of the fluid is U: the box average (sphere at rest
    # included) is U times the fluid's share
    Ubar = U * (1 - math.pi / 6 * D ** 3 / (L[0] * L[1] * L[2]))
    T = T * D / U
    dt = 0.4 * h / (1.6 * U)
    case = ic.sphere_case(vd.quick_name("sphereRe100-%d-%gx%gx%g%s" % ((resolution,) + box + (
                              "-fringe" if fringe else "",)), quick), n, L,
                          [(L[0] / 4, L[1] / 2, L[2] / 2, D)], nu, Ubar, T, dt,
                          ibm=ic.ibm_dict(retraction=0.3), writeInterval=T,
                          U0="uniform (%r 0 0)" % Ubar)
    ic.set_convection(case, CONVECTION)
    if fringe:
        # The last quarter of the box drives the wake back to the uniform
        # stream Ubar (the flow rate per cross-section): an inflow 2-3 D
        # upstream of the sphere
        fc.write(case, "constant/fringeProperties",
                 "active yes; direction 0; start %r; length %r; rampLength %r; U (%r 0 0);\n"
                 % (0.75 * L[0], 0.25 * L[0], 0.08 * L[0], Ubar))
    start = time.time()
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    wall = time.time() - start
    F = ic.read_cloud_field(case, fc.latest_time(case), "hydroForce")[0][0]
    cd = F / (0.5 * U * U * math.pi * D * D / 4)
    return {"box / D": list(box), "D/dx": resolution, "cells": n[0] * n[1] * n[2],
            "steps": int(round(T / dt)), "wall time [s]": wall, "cores": 1,
            "Cd": cd, "reference Cd": CD_REF, "relative error": cd / CD_REF - 1,
            "convection": CONVECTION,
            "blockage (sphere / cross-section area)": math.pi / 4 / (L[1] * L[2])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--resolution", type=int, default=10, help="D/dx")
    ap.add_argument("--quick", action="store_true",
                    help="D/dx 8, 8 x 4 x 4 D with the fringe, 20 D/U; no results file")
    a = ap.parse_args()
    if a.quick:
        r = drag_case(QUICK["resolution"], QUICK["box"], True, QUICK["T"], quick=True)
        print("box %s D/dx %d fringe: Cd %.4f (error %+.2f%%), %d cells, %d steps, %.0f s"
              % (QUICK["box"], QUICK["resolution"], r["Cd"], 100 * r["relative error"],
                 r["cells"], r["steps"], r["wall time [s]"]), flush=True)
        check = vd.Bounds("sphere at Re 100 (quick)")
        check.within("Cd/Cd_JP - 1, D/dx %d, box %s with the fringe, %g D/U"
                     % (QUICK["resolution"], "x".join(map(str, QUICK["box"])), QUICK["T"]),
                     r["relative error"], *QUICK_BOUND)
        check.done()
    res = a.resolution
    runs = []
    for box, fringe in (((8, 4, 4), False), ((12, 6, 6), False), ((8, 4, 4), True),
                        ((12, 6, 6), True), ((16, 8, 8), True)):
        r = drag_case(res, box, fringe)
        r["fringe region (last quarter of the box)"] = fringe
        runs.append(r)
        print("box %s D/dx %d fringe %s: Cd %.4f (error %+.2f%%), %d cells, %d steps, %.0f s"
              % (box, res, fringe, r["Cd"], 100 * r["relative error"], r["cells"], r["steps"],
                 r["wall time [s]"]), flush=True)
    check = vd.Bounds("sphere at Re 100")
    check.within("Cd/Cd_JP - 1, D/dx %d, box 16 x 8 x 8 D with the fringe" % res,
                 runs[-1]["relative error"], *BOUND)
    out = {"name": "sphere-re100",
           "what": "fixed sphere at Re = 100 in a triply periodic box at constant flow rate; "
                   "drag from the markers (hydroForce); two boxes, each without and with a "
                   "fringe region (the last quarter of the box drives the wake back to the "
                   "uniform stream, src/fluid/fringeRegion), show the confinement",
           "reference": "Johnson & Patel (1999): Cd = 1.087 (J. Fluid Mech. 378)",
           "command": "python3 tests/validation/sphereRe100/run.py --resolution %d" % res,
           "settings": "kernel roma3, nPasses 2, retraction 0.3, explicit viscous terms, "
                       "RK3 convection %s, CFL 0.4, 40 D/U" % CONVECTION,
           "machine": benchutil.machine(),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "bounds": check.rows, "runs": runs}
    with open(os.path.join(HERE, "..", "..", "results", "sphere-re100.json"), "w") as f:
        json.dump(out, f, indent=1)
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
