#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A sphere spinning at a fixed rate omega in fluid at rest (Stokes, Re =
omega a^2/nu = 0.01): torque against 8 pi mu a^3 omega.  The box is periodic
(one sphere per cube of side L), whose images add a correction of order
(D/L)^3: the torque is computed in two boxes, L = 3 D and 4.5 D, and
extrapolated as T(L) = T_inf (1 + c (D/L)^3).  Writes
tests/results/rotating-sphere.json and checks the extrapolated torque of the
retracted markers against BOUND (README): exit 1 outside it.

    python3 tests/validation/rotatingSphere/run.py [--quick]

--quick: retraction 0.3, the L = 3 D box only (seconds), the torque there
against QUICK_BOUND; cases in tests/work/quick-*, no results file.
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

# T_inf/(8 pi mu a^3 omega) with retraction 0.3 (the full run: 1.0206; the
# markers on the surface give 1.261)
BOUND = (1.005, 1.035)
# quick: T/(8 pi mu a^3 omega) in the 3 D box (1.0414 there; on the
# surface 1.2928)
QUICK_BOUND = (1.03, 1.053)


def spin_case(resolution, box, retraction, quick=False):
    D, nu, omega = 1.0, 1.0, 0.04
    N = int(round(box * resolution))
    L = N / resolution * D
    h = L / N
    dt = 0.45 * h * h / (3 * nu)
    T = 0.5 * L * L / nu
    case = ic.sphere_case(vd.quick_name("rotatingSphere-%d-%d-%g" % (resolution, N, retraction),
                                      quick),
                          (N, N, N), (L, L, L), [(L / 2, L / 2, L / 2, D)], nu, 0.0, T, dt,
                          ibm=ic.ibm_dict(retraction=retraction),
                          motion="prescribedMotion { U (0 0 0); omega (0 0 %r); }" % omega,
                          writeInterval=T)
    start = time.time()
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    wall = time.time() - start
    torque = ic.read_cloud_field(case, fc.latest_time(case), "hydroTorque")[0][2]
    ref = 8 * math.pi * nu * (D / 2) ** 3 * omega
    steps = int(round(T / dt))
    return {"D/dx": resolution, "L/D": L / D, "cells": N ** 3, "steps": steps,
            "wall time [s]": wall, "cores": 1, "retraction": retraction,
            "torque": -torque, "8 pi mu a^3 omega": ref, "ratio": -torque / ref}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="retraction 0.3, the 3 D box only; no results file")
    if ap.parse_args().quick:
        r = spin_case(8, 3, 0.3, quick=True)
        print("rd 0.3 D/dx 8 L/D %.2f: T/(8 pi mu a^3 omega) = %.4f (%d cells, %.0f s)"
              % (r["L/D"], r["ratio"], r["cells"], r["wall time [s]"]), flush=True)
        check = vd.Bounds("rotating sphere (quick)")
        check.within("T/(8 pi mu a^3 omega), retraction 0.3, D/dx 8, L = 3 D", r["ratio"],
                     *QUICK_BOUND)
        check.done()
    runs = []
    for rd in (0.0, 0.3):
        pair = [spin_case(8, box, rd) for box in (3, 4.5)]
        for r in pair:
            print("rd %.1f D/dx %d L/D %.2f: T/(8 pi mu a^3 omega) = %.4f (%d cells, %.0f s)"
                  % (rd, r["D/dx"], r["L/D"], r["ratio"], r["cells"], r["wall time [s]"]),
                  flush=True)
        (a, b) = pair
        xa, xb = a["L/D"] ** -3, b["L/D"] ** -3
        c = (a["ratio"] - b["ratio"]) / (b["ratio"] * xa - a["ratio"] * xb)
        tinf = a["ratio"] / (1 + c * xa)
        runs += pair
        runs.append({"retraction": rd, "D/dx": 8, "extrapolated ratio": tinf,
                     "relative error": tinf - 1, "box coefficient c": c})
        print("rd %.1f: extrapolated %.4f (error %+.2f%%), c = %.3g" % (rd, tinf, 100 * (tinf - 1), c))
    check = vd.Bounds("rotating sphere")
    check.within("extrapolated T_inf/(8 pi mu a^3 omega), retraction 0.3, D/dx 8",
                 runs[-1]["extrapolated ratio"], *BOUND)
    out = {"name": "rotating-sphere",
           "what": "sphere spinning at omega in fluid at rest, periodic cube, Stokes; torque "
                   "from the markers (hydroTorque), extrapolated in (D/L)^3 from two boxes",
           "reference": "Stokes: T = 8 pi mu a^3 omega",
           "command": "python3 tests/validation/rotatingSphere/run.py",
           "settings": "kernel roma3, nPasses 2, explicit viscous terms, Di 0.45, 0.5 L^2/nu",
           "machine": benchutil.machine(),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "bounds": check.rows, "runs": runs}
    with open(os.path.join(HERE, "..", "..", "results", "rotating-sphere.json"), "w") as f:
        json.dump(out, f, indent=1)
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
