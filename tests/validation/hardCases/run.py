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
Writes tests/results/coupled-hard-cases.json.

    python3 tests/validation/hardCases/run.py [--resolution 8] [--time 30]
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

RESULT = os.path.join(HERE, "..", "..", "results", "coupled-hard-cases.json")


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
                    and 0 <= r["simulated time [D/u_g]"] - T < 40 * r["deltaT [D/u_g]"]):
                return dict(r, source="tests/results/settling-sphere.json")
    rec, series = settling.settle(resolution, 16, T, name="hardCases-rising")
    rec["Re against time"] = series
    return rec


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--resolution", type=int, default=8)
    ap.add_argument("--time", type=float, default=30.0)
    ap.add_argument("--reuse", action="store_true", help="read finished runs, do not repeat them")
    a = ap.parse_args()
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
                       "terms, cartesian operators, FFT solves",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "rising": rising, "at rest": rest}
    benchutil.write_json(RESULT, out)
    print("wrote", os.path.normpath(RESULT))


if __name__ == "__main__":
    main()
