#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A neutrally buoyant sphere (D = 1) free on the centreline of plane Couette
flow: walls at y = 0 and H moving at -U and +U along x (0/U fixedValue),
shear rate G = 2U/H, Re_p = G a^2/nu = 0.025; periodic in x and z.  Stokes:
the torque-free sphere stays where it is and turns at -G/2 about z.  The
fluid starts as the linear profile, the sphere at rest.  Writes
tests/results/couette-sphere.json (merging runs of earlier invocations) and
checks each run in the 5 D box against BOUND and DRIFT (README): exit 1
outside.

    python3 tests/validation/couetteSphere/run.py [--resolution 8,12] [--box 5]
        [--operators cartesian,generic] [--quick]

--quick: D/dx 8, 0.5 D^2/nu (the sphere spins up within 0.25), against
QUICK_BOUND; cases in tests/work/quick-*, no results file.
"""
import argparse
import math
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

G, NU = 0.1, 1.0
RESULT = os.path.join(HERE, "..", "..", "results", "couette-sphere.json")
# omega_z/(-G/2) - 1 in the 5 D box: -0.16% (D/dx 8), -0.15% (12), the
# walls' effect (8 D box: -0.03%); the largest drift off the centreline 4.3e-6 D
BOUND = (-0.004, 0.001)
DRIFT = 1e-4
# quick: -0.180% (not yet the steady -0.16%; virtualMass 0 moves it by 1e-5)
QUICK = dict(resolution=8, time=0.5)
QUICK_BOUND = (-0.0025, -0.0012)


def couette(resolution, box=5.0, operators="cartesian", T=1.0, writes=20, name="couetteSphere",
            offset=0.0):
    """box: H/D and the periodic lengths in D; offset: the sphere's start
    above the centreline [D].  Returns the run's record and its series."""
    n, L = cc.grid((box, box, box), resolution)
    H = L[1]
    h = L[0] / n[0]
    dt = 0.45 * h * h / (3 * NU)
    steps = writes * int(math.ceil(T / dt / writes))
    U0 = fc.vector_list([(G * (y - H / 2), 0, 0) for (x, y, z) in fc.cell_centres(n, L)])
    y0 = H / 2 + offset
    # no weight: the contact stiffness is that of 17000 weights of the sphere at g = 1 per D
    case = cc.sphere_box("%s-%d-%g-%s" % (name, resolution, box, operators), n, L,
                         [(L[0] / 2, y0, L[2] / 2, 1.0)], NU, 1.0, 1.0, (0, -1, 0),
                         steps, dt, steps // writes, patches=fc.channel_patches(),
                         operators=operators, U0=U0, kn=17000 * cc.sphere_volume(1.0),
                         wall_velocity={"bottom": (-G * H / 2, 0, 0), "top": (G * H / 2, 0, 0)})
    wall = cc.run(case)
    rows = [(t, U[0], om[0], x[0][1] - y0) for t, x, U, om in cc.history(case) if t > 0]
    ratio = [r[2][2] / (-G / 2) for r in rows]
    rate, spread = cc.steady_value(ratio)
    rec = {"D/dx": resolution, "H/D": H, "box / D": list(L), "operators": operators,
           "cells": cc.cells(n), "steps": steps, "simulated time [D^2/nu]": steps * dt,
           "wall time [s]": wall, "cores": 1, "Re_p = G a^2/nu": G * 0.25 / NU,
           "omega_z / (-G/2) (mean of the last quarter)": rate,
           "spread over the last quarter": spread, "relative error": rate - 1,
           "largest |y - y0| / D": max(abs(r[3]) for r in rows),
           "largest |u_p| / (G D)": max(math.sqrt(sum(c * c for c in r[1])) for r in rows) / G,
           "largest |omega_x|, |omega_y| / G": max(max(abs(r[2][0]), abs(r[2][1])) for r in rows) / G,
           "case": os.path.relpath(case, fc.PROJECT)}
    return rec, [(r[0], r[2][2] / (-G / 2), r[3]) for r in rows]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--resolution", default="8,12")
    ap.add_argument("--box", default="5")
    ap.add_argument("--operators", default="cartesian")
    ap.add_argument("--quick", action="store_true", help="D/dx 8, 0.5 D^2/nu; no results file")
    a = ap.parse_args()
    if a.quick:
        rec, _ = couette(QUICK["resolution"], T=QUICK["time"], name="quick-couetteSphere")
        print("D/dx %d: omega/(-G/2) = %.5f (%+.3f%%), drift %.1e D, %.0f s" % (
            rec["D/dx"], rec["omega_z / (-G/2) (mean of the last quarter)"],
            100 * rec["relative error"], rec["largest |y - y0| / D"], rec["wall time [s]"]))
        check = vd.Bounds("Couette sphere (quick)")
        check.within("omega_z/(-G/2) - 1, D/dx %d, %g D^2/nu" % (QUICK["resolution"],
                                                                 QUICK["time"]),
                     rec["relative error"], *QUICK_BOUND)
        check.within("largest drift off the centreline [D]", rec["largest |y - y0| / D"],
                     0.0, DRIFT, "%.2g")
        check.done()
    check = vd.Bounds("Couette sphere")
    load = os.getloadavg()
    runs = []
    for box in [float(b) for b in a.box.split(",")]:
        for ops in a.operators.split(","):
            for res in [int(r) for r in a.resolution.split(",")]:
                rec, series = couette(res, box, ops)
                rec["omega_z/(-G/2) and y - y0 against time"] = series
                rec["commit"] = benchutil.git_commit()
                runs.append(rec)
                print("D/dx %d, H %g D, %s: omega/(-G/2) = %.4f (%+.2f%%), drift %.1e D, "
                      "%d cells, %.0f s" % (res, box, ops, rec["omega_z / (-G/2) (mean of the last quarter)"],
                                            100 * rec["relative error"], rec["largest |y - y0| / D"],
                                            rec["cells"], rec["wall time [s]"]), flush=True)
                if box == 5:
                    check.within("omega_z/(-G/2) - 1, D/dx %d, %s" % (res, ops),
                                 rec["relative error"], *BOUND)
                check.within("D/dx %d, H %g D: largest drift off the centreline [D]" % (res, box),
                             rec["largest |y - y0| / D"], 0.0, DRIFT, "%.2g")
    runs = cc.merged_runs(RESULT, runs, ("D/dx", "H/D", "operators"))
    out = {"name": "couette-sphere",
           "what": "neutrally buoyant free sphere on the centreline of plane Couette flow "
                   "(moving walls: 0/U fixedValue -U, +U), periodic in x and z, Re_p 0.025: "
                   "rotation rate and drift",
           "reference": "Stokes: a torque-free sphere in simple shear of rate G turns at G/2 "
                        "; by symmetry it stays on the centreline",
           "command": "python3 tests/validation/couetteSphere/run.py --resolution %s --box %s "
                      "--operators %s" % (a.resolution, a.box, a.operators),
           "settings": "mode coupled, kernel roma3, nPasses 2, retraction 0.3, explicit viscous "
                       "terms at Di 0.45, FFT solves, 1 D^2/nu from the linear profile",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "runs": sorted(runs, key=lambda r: (r["H/D"], r["operators"], r["D/dx"]))}
    benchutil.write_json(RESULT, out)
    print("wrote", os.path.normpath(RESULT))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
