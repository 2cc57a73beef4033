#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stokes flow through a simple-cubic array of spheres (one fixed sphere in a
triply periodic cube) against Zick & Homsy (1982): the drag coefficient
K = F/(6 pi mu a U) at solid fractions 0.064 and 0.216, at D/dx about 8, 12, 16
(and 24 at 0.216), with the markers on the surface (retraction 0) and
retracted by 0.3 dx (Breugem 2012).  Writes tests/results/stokes-array.json.

    python3 tests/validation/stokesArray/run.py [--quick]
"""
import json
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402

ZICK_HOMSY = {0.064: 2.810, 0.216: 7.442}


def main():
    quick = "--quick" in sys.argv
    runs = []
    for phi in (0.064, 0.216):
        for rd in (0.0, 0.3):
            res = (8, 12) if quick else ((8, 12, 16, 24) if phi == 0.216 else (8, 12, 16))
            for r in res:
                K, dx, cells, steps, wall, bal = ic.stokes_case(phi, r, rd)
                err = K / ZICK_HOMSY[phi] - 1
                runs.append({"solid fraction": phi, "retraction": rd, "D/dx": dx,
                             "cells": cells, "steps": steps, "wall time [s]": wall,
                             "cores": 1, "K": K, "reference K": ZICK_HOMSY[phi],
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
    out = {
        "name": "stokes-array",
        "what": "Stokes flow (Re = 0.01) through a simple-cubic array of fixed spheres: one "
                "sphere in a triply periodic cube driven at constant superficial velocity U; "
                "K = F/(6 pi mu a U), F the hydrodynamic force on the sphere (it equals the "
                "driving pressure gradient times the cell volume: 'momentum balance error')",
        "reference": "Zick & Homsy (1982), J. Fluid Mech. 115, table 2",
        "command": "python3 tests/validation/stokesArray/run.py" + (" --quick" if quick else ""),
        "settings": "kernel roma3, nPasses 2, explicit viscous terms at diffusion number 0.45, "
                    "cartesian operators, FFT solves, 0.6 L^2/nu simulated",
        "machine": benchutil.machine(),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "runs": runs,
    }
    path = os.path.join(HERE, "..", "..", "results",
                        "stokes-array%s.json" % ("-quick" if quick else ""))
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
    print("wrote", os.path.normpath(path))


if __name__ == "__main__":
    main()
