#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Hard cases of the coupled solver (issue 12), each run to the end with every
particle kept and no blow-up:
- light spheres (rho_p/rho_f = 0.5 and 0.3) rising from rest at Ga = 144 in
  the periodic box of settlingSphere: the steady terminal Re does not depend
  on the density ratio (no particle inertia in the balance of weight and
  drag; Ga 144 is below the first path bifurcation, Ga 155.8, for any
  ratio), so it is compared with the heavy sphere's (ratio 1.5) on the same
  grid and with 185.08 (Uhlmann & Dusek 2014);
- a neutrally buoyant sphere at rest in fluid at rest, under gravity, two
  grid spacings above the bottom wall of a closed channel: it stays at rest.
Writes tests/results/coupled-hard-cases.json and checks the figures against
BOUNDS (README): exit 1 when one lies outside, when a run stopped or blew up
or lost its sphere.

    python3 tests/validation/hardCases/run.py [--resolution 8] [--time 30] [--quick]

--quick: the light sphere (0.5) at D/dx 6, retraction 0.5, held in the
inflow until 6 D/u_g, then free to 16 D/u_g, and the sphere at rest for 200
steps at D/dx 6; Re against QUICK_BOUND; cases in tests/work/quick-*, no
results file.
"""
import argparse
import json
import math
import re
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from validation.settlingSphere import run as settling  # noqa: E402
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

RESULT = os.path.join(HERE, "..", "..", "results", "coupled-hard-cases.json")
# D/dx 8, retraction 0.3, RK3 convection fourthOrder (the default): the light
# spheres' Re (0.5, 0.3) against the heavy one's -0.34%, -0.70% and against
# 185.08 -1.53%, -1.88% (the heavy sphere -1.19%); convection linear: -0.06%,
# -0.07% and -4.51%, -4.52% (heavy -4.21% to -4.45%); at rest: exactly 0
BOUNDS = {"fourthOrder": {"against the heavy sphere": (-0.0095, 0.0),
                          "against 185.08": (-0.025, -0.01)},
          "linear": {"against the heavy sphere": (-0.005, 0.005),
                     "against 185.08": (-0.055, -0.03)},
          "at rest": 1e-10}
CONVECTION = "fourthOrder"
# quick (RK3 convection fourthOrder): +1.47% (virtualMass 0: +1.88%; convection
# linear: -1.61%; ratio 0.3 at D/dx 6 diverges at 16 D/u_g)
QUICK = dict(resolution=6, ratio=0.5, retraction=0.5, release=6.0, time=16.0, rest_steps=200)
QUICK_BOUND = (0.0133, 0.0161)


def at_rest(resolution=8, steps=400, name="hardCases-atRest"):
    """Neutrally buoyant sphere 2 dx above the bottom wall, g = 1, nu = 0.01
    (units D = 1).  Returns the record: the largest particle speed, spin,
    displacement and fluid speed over the run."""
    n, L = cc.grid((4, 4, 4), resolution)
    h = L[0] / n[0]
    dt = 0.45 * h * h / (3 * 0.01)
    x0 = (L[0] / 2, 0.5 + 2 * h, L[2] / 2)
    case = cc.sphere_box(name, n, L, [x0 + (1.0,)], 0.01, 1.0, 1.0, (0, -1, 0), steps, dt,
                         steps // 10, patches=fc.channel_patches(),
                         kn=17000 * cc.sphere_volume(1.0))
    wall = cc.run(case)
    hist = cc.history(case)
    last = fc.latest_time(case)
    try:
        Uf = fc.read_internal(case, last, "U")
    except ValueError:                   # written as uniform: still exactly at rest
        text = open(os.path.join(case, last, "U")).read()
        Uf = [tuple(float(c) for c in re.search(
            r"internalField\s+uniform\s+\(([^)]*)\)", text).group(1).split())]
    return {"D/dx": resolution, "cells": cc.cells(n), "steps": steps, "wall time [s]": wall,
            "cores": 1, "particles at the end": len(hist[-1][1]),
            "largest |u_p| [sqrt(g D)]": max(math.sqrt(sum(c * c for c in U[0]))
                                               for _, _, U, _ in hist),
            "largest |omega| [sqrt(g/D)]": max(math.sqrt(sum(c * c for c in om[0]))
                                                 for _, _, _, om in hist),
            "largest displacement [D]": max(math.sqrt(sum((a - b) ** 2 for a, b in zip(x[0], x0)))
                                            for _, x, _, _ in hist),
            "largest fluid |u| at the end [sqrt(g D)]": max(math.sqrt(sum(c * c for c in u))
                                                            for u in Uf),
            "case": os.path.relpath(case, fc.PROJECT)}


def heavy_run(resolution, T):
    """The heavy sphere's run of settlingSphere on this grid and for this
    time if its results hold it, else a new run."""
    path = os.path.join(HERE, "..", "..", "results", "settling-sphere.json")
    if os.path.exists(path):
        for r in json.load(open(path))["runs"]:
            if (r["D/dx"] == resolution and r["fringe"] and r["mode"] == "coupled"
                    and r["retraction [dx]"] == 0.3 and r["start"] == "rest"
                    and r.get("convection", "linear") == CONVECTION
                    and r.get("box / D", [0, 16.0])[1] == 16.0
                    and 0 <= r["simulated time [D/u_g]"] - T < 40 * r["deltaT [D/u_g]"]):
                return dict(r, source="tests/results/settling-sphere.json")
    rec, series = settling.settle(resolution, 16, T, name="hardCases-rising")
    rec["Re against time"] = series
    return rec


def check_rest(check, rest):
    check.that(rest["particles at the end"] == 1, "at rest: the sphere is kept")
    check.within("at rest: largest |u_p|, |omega| and displacement",
                 max(rest["largest |u_p| [sqrt(g D)]"], rest["largest |omega| [sqrt(g/D)]"],
                     rest["largest displacement [D]"]), 0.0, BOUNDS["at rest"], "%.2g")


def check_rising(check, rec):
    """A light sphere's run: finished, no blow-up, kept."""
    ratio = rec["density ratio"]
    check.that("failed" not in rec, "ratio %g: the run finished%s"
               % (ratio, "" if "failed" not in rec else " (%s)" % rec["failed"][-300:]))
    if "failed" not in rec:
        case = os.path.join(fc.PROJECT, rec["case"])
        check.that(not cc.blew_up(case), "ratio %g: no nan or inf in the log" % ratio)
        check.that(len(cc.history(case)[-1][1]) == 1, "ratio %g: the sphere is kept" % ratio)


def quick():
    """The quick mode: exits."""
    check = vd.Bounds("hard cases (quick)")
    try:
        rec, series = settling.settle(QUICK["resolution"], 16, QUICK["time"],
                                      ratio=QUICK["ratio"], name="quick-hardCases-rising",
                                      retraction=QUICK["retraction"], release=QUICK["release"])
    except fc.RunError as e:
        rec = {"density ratio": QUICK["ratio"], "failed": str(e)[-1500:]}
    check_rising(check, rec)
    err = rec.get("terminal Re (mean of the last quarter)", float("nan")) / settling.RE_REF - 1
    print("ratio %g, D/dx %d: Re %+.2f%% from 185.08" % (QUICK["ratio"], QUICK["resolution"],
                                                        100 * err), flush=True)
    check.within("ratio %g: Re/185.08 - 1, D/dx %d, retraction %g, released at %g D/u_g"
                 % (QUICK["ratio"], QUICK["resolution"], QUICK["retraction"], QUICK["release"]),
                 err, *QUICK_BOUND)
    check_rest(check, at_rest(QUICK["resolution"], QUICK["rest_steps"],
                              name="quick-hardCases-atRest"))
    check.done()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--resolution", type=int, default=8)
    ap.add_argument("--time", type=float, default=30.0)
    ap.add_argument("--reuse", action="store_true", help="read finished runs, do not repeat them")
    ap.add_argument("--quick", action="store_true",
                    help="ratio 0.5 at D/dx 6, 16 D/u_g, and the sphere at rest; no results file")
    a = ap.parse_args()
    if a.quick:
        quick()
    load = os.getloadavg()
    rising = [heavy_run(a.resolution, a.time)]
    for ratio in (0.5, 0.3):
        try:
            rec, series = settling.settle(a.resolution, 16, a.time, ratio=ratio,
                                          name="hardCases-rising", reuse=a.reuse)
            rec["Re against time"] = series
            rec["blew up"] = cc.blew_up(os.path.join(fc.PROJECT, rec["case"]))
        except fc.RunError as e:
            rec = {"density ratio": ratio, "D/dx": a.resolution, "failed": str(e)[-1500:]}
        rising.append(rec)
        print(ratio, {k: v for k, v in rec.items() if k != "Re against time"}, flush=True)
    heavy = rising[0].get("terminal Re (mean of the last quarter)")
    for rec in rising[1:]:
        Re = rec.get("terminal Re (mean of the last quarter)")
        if Re and heavy:
            rec["relative difference from the heavy sphere's Re"] = Re / heavy - 1
            rec["relative error against 185.08"] = Re / settling.RE_REF - 1
    rest = at_rest(a.resolution)
    print(rest, flush=True)
    check = vd.Bounds("hard cases")
    for rec in rising[1:]:
        check_rising(check, rec)
        for what in ("against the heavy sphere", "against 185.08"):
            key = ("relative difference from the heavy sphere's Re" if what.endswith("sphere")
                   else "relative error against 185.08")
            check.within("ratio %g: Re %s, D/dx %d" % (rec["density ratio"], what, a.resolution),
                         rec.get(key), *BOUNDS[CONVECTION][what])
    check_rest(check, rest)
    out = {"name": "coupled-hard-cases",
           "what": "light spheres rising from rest at Ga 144 (density ratios 0.5, 0.3; the "
                   "heavy 1.5 on the same grid for comparison) in the periodic 5.34 x 16 x 5.34 D "
                   "box of settlingSphere; a neutrally buoyant sphere at rest near the bottom "
                   "wall under gravity",
           "reference": "the terminal Re is independent of the density ratio in the steady "
                        "regime; Uhlmann & Dusek (2014) Re = 185.08 at Ga 144; rest: exact",
           "command": "python3 tests/validation/hardCases/run.py --resolution %d --time %g"
                      % (a.resolution, a.time),
           "settings": "mode coupled, kernel roma3, nPasses 2, retraction 0.3, explicit viscous "
                       "terms, cartesian operators, RK3 convection %s, FFT solves" % CONVECTION,
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "bounds": check.rows, "rising": rising, "at rest": rest}
    benchutil.write_json(RESULT, out)
    print("wrote", os.path.normpath(RESULT))
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
