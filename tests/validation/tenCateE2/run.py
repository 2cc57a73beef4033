#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""ten Cate et al. (2002), case E2: a sphere (D = 15 mm, rho_p = 1120 kg/m^3)
released at rest with its centre 127.5 mm above the bottom wall settles onto
it in silicone oil (rho_f = 965 kg/m^3, mu = 0.212 Pa s).  Reference
u_inf = 0.060 m/s, Re = 4.1, u_max/u_inf = 0.953.  The paper's box
(100 x 160 x 100 mm) is closed; ours has walls at the bottom and top and is
periodic in x and z (the grid layer's only choice): the sphere sees images
every 100 mm instead of walls 50 mm away.  A wider box shows that effect.
SI units.  Writes tests/results/ten-cate-e2.json (merging runs of earlier
invocations) and checks u_max/u_inf of each run in the paper's width at 55
cells against BOUND (README), and that the sphere stops without rebound:
exit 1 outside.

    python3 tests/validation/tenCateE2/run.py [--cells 55] [--width 100] [--quick]

--quick: 30 cells across (D/dx 4.5) for 2 s, past u_max (seconds), u_max/u_inf
against QUICK_BOUND; cases in tests/work/quick-*, no results file.
"""
import argparse
import math
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import coupledcase as cc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

D, RHO_P, RHO_F, MU = 0.015, 1120.0, 965.0, 0.212
U_INF, UMAX_RATIO, RE_REF = 0.060, 0.953, 4.1
HEIGHT, RELEASE, G = 0.160, 0.1275, 9.81
RESULT = os.path.join(HERE, "..", "..", "results", "ten-cate-e2.json")
# (u_max/u_inf)/0.953 - 1 in the 100 mm periodic box at 55 cells (D/dx
# 8.25): +1.1% (149 mm: +3.4%)
BOUND = (-0.01, 0.03)
# quick: -5.54% at D/dx 4.5 (virtualMass 0 gives -5.05%)
QUICK = dict(cells=30, time=2.0)
QUICK_BOUND = (-0.058, -0.053)
# After the contact the gap stays within 1% of D of its smallest and no write
# sees the sphere rise faster than 5% of u_inf: fourthOrder 6e-5 D and +1.6%
# (a write inside the contact, with the spring giving back a little of the
# speed), linear 0 and 0; a nearly elastic contact (epsD 0.99) +10.6%, its
# gap held by the fluid to 3e-4 D
REBOUND, REBOUND_SPEED = 0.01, 0.05
CONVECTION = "fourthOrder"


def e2(nx, width=0.100, T=3.5, writes=100, quick=False):
    """nx cells across the 100 mm of the paper's box (a multiple of 5)."""
    h = 0.100 / nx
    n = (int(round(width / h)), int(round(HEIGHT / h)), int(round(width / h)))
    L = (n[0] * h, n[1] * h, n[2] * h)
    nu = MU / RHO_F
    dt = 0.45 * h * h / (3 * nu)          # explicit viscous terms at Di 0.45
    steps = writes * int(math.ceil(T / dt / writes))
    case = cc.sphere_box(vd.quick_name("tenCateE2-%d-%g" % (nx, width * 1000), quick), n, L,
                         [(L[0] / 2, RELEASE, L[2] / 2, D)], nu, RHO_P, RHO_F, (0, -G, 0),
                         steps, dt, steps // writes, patches=fc.channel_patches())
    ic.set_convection(case, CONVECTION)
    wall = cc.run(case)
    cc.prune_fields(case)
    rows = [(t, x[0][1], U[0][1]) for t, x, U, _ in cc.history(case)]
    umax = max(-r[2] for r in rows)
    tmax = next(r[0] for r in rows if -r[2] == umax)
    gaps = [(r[0], (r[1] - D / 2) / D, r[2]) for r in rows]
    gap_min = min(g[1] for g in gaps)
    t_contact = next((g[0] for g in gaps if g[1] <= 1.0 / (D / h) + 1e-12), None)
    after = [g for g in gaps if t_contact is not None and g[0] >= t_contact]
    rebound = max([g[2] for g in after] or [0.0])
    # the sphere leaves the wall: the gap grows after the contact
    lift = max(g[1] for g in after) - min(g[1] for g in after) if after else None
    return {"cells across 100 mm": nx, "D/dx": D / h, "box [m]": list(L), "cells": cc.cells(n),
            "steps": steps, "deltaT [s]": dt, "wall time [s]": wall, "cores": 1,
            "convection": CONVECTION,
            "u_max [m/s]": umax, "time of u_max [s]": tmax,
            "u_max/u_inf": umax / U_INF, "relative error of u_max/u_inf": umax / U_INF / UMAX_RATIO - 1,
            "Re at u_max": RHO_F * umax * D / MU,
            "smallest gap / D": gap_min,
            "time the gap reached one grid spacing (Delta_c) [s]": t_contact,
            "largest upward velocity after that [m/s]": rebound,
            "largest rise of the gap after that / D": lift,
            "final gap / D": gaps[-1][1], "final velocity [m/s]": gaps[-1][2],
            "gap / D and velocity [m/s] against time [s]": gaps, "case": os.path.relpath(case, fc.PROJECT)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", default="55")
    ap.add_argument("--width", default="100", help="box width in x and z [mm]")
    ap.add_argument("--time", type=float, default=3.5)
    ap.add_argument("--quick", action="store_true",
                    help="30 cells across, 2 s; no results file")
    a = ap.parse_args()
    if a.quick:
        a.cells, a.width, a.time = str(QUICK["cells"]), "100", QUICK["time"]
    load = os.getloadavg()
    runs = []
    check = vd.Bounds("ten Cate E2" + (" (quick)" if a.quick else ""))
    for width in [float(w) / 1000 for w in a.width.split(",")]:
        for nx in [int(c) for c in a.cells.split(",")]:
            r = e2(nx, width, a.time, quick=a.quick)
            r["commit"] = benchutil.git_commit()
            runs.append(r)
            print("D/dx %.2f, box %g mm: u_max %.4f m/s, u_max/u_inf %.3f (ref %.3f, %+.1f%%), "
                  "smallest gap %.3f D, rebound %.2g m/s, %.0f s"
                  % (r["D/dx"], 1000 * r["box [m]"][0], r["u_max [m/s]"], r["u_max/u_inf"],
                     UMAX_RATIO, 100 * r["relative error of u_max/u_inf"], r["smallest gap / D"],
                     r["largest upward velocity after that [m/s]"], r["wall time [s]"]), flush=True)
            if a.quick or (nx == 55 and width == 0.100):
                check.within("(u_max/u_inf)/0.953 - 1, D/dx %.2f, 100 mm box" % r["D/dx"],
                             r["relative error of u_max/u_inf"],
                             *(QUICK_BOUND if a.quick else BOUND))
            if not a.quick:
                # it reaches the wall (the contact range, one cell) and
                # stays: no rebound at St 0.5.  A write can fall inside the
                # contact, where the spring gives the sphere back a little of
                # its speed at the smallest gap: a rebound is the gap growing
                lift = r["largest rise of the gap after that / D"]
                up = r["largest upward velocity after that [m/s]"] / U_INF
                check.that(lift is not None and lift < REBOUND and up < REBOUND_SPEED
                           and abs(r["final velocity [m/s]"]) < 1e-3 * U_INF,
                           "D/dx %.2f, %g mm: the sphere reaches the wall and stays (after the "
                           "contact the gap rises by %s D, below %g, the sphere at most at %.3g "
                           "u_inf, below %g; final speed below 1e-3 u_inf)"
                           % (r["D/dx"], 1000 * r["box [m]"][0],
                              "%.2g" % lift if lift is not None else "-", REBOUND, up,
                              REBOUND_SPEED))
    if a.quick:
        check.done()
    runs = cc.merged_runs(RESULT, runs, ("cells across 100 mm", "box [m]"))
    out = {"name": "ten-cate-e2",
           "what": "sphere settling from rest onto the bottom wall (ten Cate et al. 2002, E2): "
                   "velocity against time, u_max/u_inf, the approach and the contact; walls at "
                   "the bottom and top, periodic in x and z (the paper's box is closed)",
           "reference": "ten Cate et al. (2002) E2: u_inf = 0.060 m/s, Re = 4.1, u_max/u_inf = "
                        "0.953 (Phys. Fluids 14, 2002, as transcribed in FeatFloWer's tc-ref README)",
           "command": "python3 tests/validation/tenCateE2/run.py --cells %s --width %s --time %g"
                      % (a.cells, a.width, a.time),
           "settings": "mode coupled, SI units, kernel roma3, nPasses 2, retraction 0.3, "
                       "explicit viscous terms at Di 0.45, cartesian operators, contacts of the "
                       "paper (Delta_c = dx, k_n = 17000 W/D, eps_d 0.3, mu_c 0.4), nSubSteps auto",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "runs": sorted(runs, key=lambda r: (r["box [m]"][0], r["D/dx"]))}
    benchutil.write_json(RESULT, out)
    print("wrote", os.path.normpath(RESULT))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
