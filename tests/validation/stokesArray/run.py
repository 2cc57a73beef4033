#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stokes flow through a simple-cubic array of spheres (one fixed sphere in a
triply periodic cube) against Zick & Homsy (1982): the drag coefficient
K = F/(6 pi mu a U) at solid fractions 0.064 and 0.216, at D/dx about 8, 12, 16
(and 24 at 0.216), with the markers on the surface (retraction 0) and
retracted by 0.3 dx (Breugem 2012).  Writes tests/results/stokes-array.json
and checks the figures against the bounds of BOUNDS (README): exit 1 when
one lies outside.

    python3 tests/validation/stokesArray/run.py [--quick] [--convection C]

--quick: solid fraction 0.216, retraction 0.3, D/dx 8 and 12 (seconds), its
own bounds (QUICK_BOUNDS); cases in tests/work/quick-*, no results file.
--convection linear | cubic: the RK3 convection of the cartesian path
(default fourthOrder); their results go to stokes-array-<C>.json.
"""
import argparse
import json
import math
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

ZICK_HOMSY = {0.064: 2.810, 0.216: 7.442}
# K/K_ZH - 1 with retraction 0.3 at the finest grids (full runs +1.23% and
# +0.98%), and the observed order between the two finest (2.44, 2.54)
BOUNDS = {(0.064, 16): (0.0, 0.025), (0.216, 24): (0.0, 0.02)}
ORDER_MIN = 2.0
# the drag from the markers against the driving gradient times the volume
# (steady momentum balance): up to 8e-12 in the full runs, 1e-14 in quick
BALANCE = 1e-10
# quick: +12.79% and +5.63% (retraction 0 gives +63% and +35%, one forcing
# pass +1.9% at D/dx 12)
QUICK_BOUNDS = {(0.216, 8): (0.11, 0.145), (0.216, 12): (0.045, 0.068)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="phi 0.216, retraction 0.3, D/dx 8 and 12; no results file")
    ap.add_argument("--convection", choices=("linear", "cubic", "fourthOrder"),
                    default="fourthOrder", help="fvSolution RK3 convection (the default fourthOrder)")
    args = ap.parse_args()
    quick, conv = args.quick, args.convection
    tag = "" if conv == "fourthOrder" else "-" + conv
    runs = []
    for phi in ((0.216,) if quick else (0.064, 0.216)):
        for rd in ((0.3,) if quick else (0.0, 0.3)):
            res = (8, 12) if quick else ((8, 12, 16, 24) if phi == 0.216 else (8, 12, 16))
            for r in res:
                K, dx, cells, steps, wall, bal = ic.stokes_case(
                    phi, r, rd, name=vd.quick_name("stokesArray-%g-%d-%g%s" % (phi, r, rd, tag),
                                                   quick), convection=conv)
                err = K / ZICK_HOMSY[phi] - 1
                runs.append({"solid fraction": phi, "retraction": rd, "D/dx": dx,
                             "resolution": r, "cells": cells, "steps": steps,
                             "wall time [s]": wall, "cores": 1, "K": K,
                             "reference K": ZICK_HOMSY[phi],
                             "relative error": err, "momentum balance error": bal})
                print("phi %.3f rd %.1f D/dx %5.2f: K %.4f (ref %.3f, error %+.2f%%), "
                      "%d cells, %d steps, %.1f s" % (phi, rd, dx, K, ZICK_HOMSY[phi],
                                                      100 * err, cells, steps, wall), flush=True)
    for phi in (0.064, 0.216):
        for rd in (0.0, 0.3):
            sel = [r for r in runs if r["solid fraction"] == phi and r["retraction"] == rd]
            for a, b in zip(sel, sel[1:]):
                b["observed order"] = math.log(abs(a["relative error"]) / abs(b["relative error"])) \
                    / math.log(b["D/dx"] / a["D/dx"])
    check = vd.Bounds("stokes array" + (" (quick)" if quick else ""))
    for (phi, r), (low, high) in (QUICK_BOUNDS if quick else BOUNDS).items():
        row = next(x for x in runs if (x["solid fraction"], x["resolution"], x["retraction"])
                   == (phi, r, 0.3))
        check.within("K/K_ZH - 1 at phi %g, retraction 0.3, D/dx %.1f" % (phi, row["D/dx"]),
                     row["relative error"], low, high)
        check.within("phi %g, D/dx %.1f: drag against driving gradient x volume"
                     % (phi, row["D/dx"]), row["momentum balance error"], 0.0, BALANCE / (10 if quick else 1), "%.2g")
        if not quick:
            check.within("observed order at phi %g, retraction 0.3, D/dx %.1f" % (phi, row["D/dx"]),
                         row["observed order"], ORDER_MIN, 4.0, "%.3g")
    if not quick:
        out = {
            "name": "stokes-array" + tag,
            "what": "Stokes flow (Re = 0.01) through a simple-cubic array of fixed spheres: one "
                    "sphere in a triply periodic cube driven at constant superficial velocity U; "
                    "K = F/(6 pi mu a U), F the hydrodynamic force on the sphere (it equals the "
                    "driving pressure gradient times the cell volume: 'momentum balance error')",
            "reference": "Zick & Homsy (1982), J. Fluid Mech. 115, table 2",
            "command": "python3 tests/validation/stokesArray/run.py"
                       + ("" if conv == "fourthOrder" else " --convection " + conv),
            "settings": "kernel roma3, nPasses 2, explicit viscous terms at diffusion number 0.45, "
                        "cartesian operators (RK3 convection %s), FFT solves, 0.6 L^2/nu "
                        "simulated" % conv,
            "machine": benchutil.machine(),
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "bounds": check.rows,
            "runs": runs,
        }
        path = os.path.join(HERE, "..", "..", "results", "stokes-array%s.json" % tag)
        with open(path, "w") as f:
            json.dump(out, f, indent=1)
        print("wrote", os.path.normpath(path))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
