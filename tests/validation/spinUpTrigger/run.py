#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Does an open channel as small and slow as TO1-reduced's stay turbulent
from setTurbulentChannelFlow's initial field?  (issue 15: TO1's spin-up)

Open channel of depth H = 1 (no bed), free-slip top, constant flow rate,
Re = u_b H/nu, box L_x x H x L_z, H/29 cells (half of TO1-reduced's D/dx 5
for its 11.5 D of fluid), explicit viscous terms at maxCo 0.5, run to
40 H/u_b.  Per case: v_rms (flowStatistics history: the wall-normal rms
about the plane means, averaged over the height) at t = 5 ... 40, its
minimum over t > 20, in u_tau of the initial law of the wall; a case is
called turbulent when that minimum is above 0.2 u_tau (tests/unit/
flowStatistics/test_turbulence's floor: developed turbulence has about 0.6).

    python3 tests/validation/spinUpTrigger/run.py [NAME ...]

writes tests/results/spin-up-trigger.json and checks each case run with the
strong trigger (streaks 0.3, vortices 0.2 u_b, TO1's) against TURBULENT
(README): exit 1 below it or when a run stopped.

    python3 tests/validation/spinUpTrigger/run.py --quick

--quick: the TO1-reduced box at Re 2018 with the strong trigger, to 10 H/u_b
(seconds), v_rms/u_tau at the end against QUICK_BOUND; case in
tests/work/quick-*, no results file.
"""
import json
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import foamcase as fc  # noqa: E402
from testlib import channelcase as cc  # noqa: E402
from ibmDem import channelstats as cs  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

RESULT = os.path.join(HERE, "..", "..", "results", "spin-up-trigger.json")
STRONG = (0.3, 0.2)
CASES = {   # name: Re = u_b H/nu, L_x/H, L_z/H, (streaks, vortices) in u_b
    "TO1-reduced box, Re 2018, trigger 0.1/0.1": (2018, 2.79, 1.115, (0.1, 0.1)),
    "twice as wide, Re 2018, trigger 0.1/0.1": (2018, 2.79, 2.23, (0.1, 0.1)),
    "TO1-reduced box, Re 2800, trigger 0.1/0.1": (2800, 2.79, 1.115, (0.1, 0.1)),
    "TO1-reduced box, Re 2018, trigger 0.3/0.2": (2018, 2.79, 1.115, STRONG),
    "TO1-reduced box, Re 2400, trigger 0.3/0.2": (2400, 2.79, 1.115, STRONG),
}
CELLS_PER_H, END, FLOOR = 29, 40.0, 0.2
# the strong trigger keeps the flow turbulent: min v_rms/u_tau over t > 20 of
# 0.46 and 0.55 (developed channel turbulence about 0.6; decaying runs 0.11-0.24)
TURBULENT = (0.3, 1.0)
QUICK = dict(name="TO1-reduced box, Re 2018, trigger 0.3/0.2", end=10.0)
# quick: 0.597 at 10 H/u_b (the full run 0.60; the weak trigger 0.22)
QUICK_BOUND = (0.5, 0.7)


def run(name, Re, Lx, Lz, trigger, end=END, prefix="spinUpTrigger-"):
    h = 1.0 / CELLS_PER_H
    n = (int(round(Lx / h)), CELLS_PER_H, int(round(Lz / h)))
    case = cc.make(prefix + re.sub(r"[^A-Za-z0-9.]+", "-", name), n, top="slip",
                   endTime=end, writeInterval=end / 2, averagingStart=end / 2, nu=1.0 / Re,
                   maxCo=0.5, writeFormat="binary", L=(n[0] * h, 1.0, n[2] * h),
                   trigger=["-streaks", "%g" % trigger[0], "-vortices", "%g" % trigger[1]])
    out = open(os.path.join(case, "log.setTurbulentChannelFlow")).read()
    uTau = float(re.search(r"law-of-the-wall u_tau ([0-9.eE+-]+)", out).group(1))
    proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    hist = cs.read_history(cs.output_times(case, what="history.dat")[0][1])
    rows = list(zip(hist["time"], hist["vRms"]))
    at = {T: min(rows, key=lambda r: abs(r[0] - T))[1] / uTau for T in (5, 10, 20, 30, 40)
          if T <= end}
    late = min(v for t, v in rows if t > end / 2) / uTau
    return {"Re = u_b H/nu": Re, "box / H": [n[0] * h, 1.0, n[2] * h], "grid": list(n),
            "trigger (streaks, vortices) / u_b": list(trigger),
            "u_tau of the initial law of the wall / u_b": uTau,
            "v_rms / u_tau at t u_b/H": {str(k): v for k, v in at.items()},
            "min v_rms / u_tau over t > 20": late,
            "turbulent (min over t > 20 above %g u_tau)" % FLOOR: late > FLOOR,
            "wall time [s]": proc.wall, "cells": n[0] * n[1] * n[2]}


def main():
    load = os.getloadavg()
    if sys.argv[1:] == ["--quick"]:
        c = run(QUICK["name"], *CASES[QUICK["name"]], end=QUICK["end"],
                prefix=vd.quick_name("spinUpTrigger-"))
        v = c["v_rms / u_tau at t u_b/H"][str(int(QUICK["end"]))]
        print("%s: v_rms/u_tau %s (%.0f s)" % (QUICK["name"], " ".join(
            "%.3f" % x for x in c["v_rms / u_tau at t u_b/H"].values()), c["wall time [s]"]))
        check = vd.Bounds("spin-up trigger (quick)")
        check.within("%s: v_rms/u_tau at t = %g H/u_b" % (QUICK["name"], QUICK["end"]), v,
                     *QUICK_BOUND)
        check.done()
    names = sys.argv[1:] or list(CASES)
    unknown = [n for n in names if n not in CASES]
    if unknown or "-h" in names or "--help" in names:
        print("usage: run.py [NAME ...] | --quick, NAME one of:\n  " + "\n  ".join(CASES))
        sys.exit(2 if unknown and "-h" not in names and "--help" not in names else 0)
    check = vd.Bounds("spin-up trigger")
    report = json.load(open(RESULT)) if os.path.exists(RESULT) else {"cases": {}}
    for name in names:
        report["cases"][name] = run(name, *CASES[name])
        c = report["cases"][name]
        print("%s: v_rms/u_tau %s, min over t > 20 %.3f (%.0f s)" % (
            name, " ".join("%.2f" % v for v in c["v_rms / u_tau at t u_b/H"].values()),
            c["min v_rms / u_tau over t > 20"], c["wall time [s]"]), flush=True)
        if CASES[name][3] == STRONG:
            check.within("%s: min v_rms/u_tau over t > 20" % name,
                         c["min v_rms / u_tau over t > 20"], *TURBULENT)
    report.update({
        "name": "spin-up-trigger",
        "what": "open channel without a bed, depth H, free-slip top, constant flow rate, "
                "H/29 cells, explicit, maxCo 0.5, to 40 H/u_b from setTurbulentChannelFlow; "
                "TO1-reduced's fluid: H = 11.5 D, box 32 x 12.8 D = 2.79 x 1.115 H, Re 2018",
        "reference": "criterion of tests/unit/flowStatistics/test_turbulence: v_rms above 0.2 u_tau "
                     "(developed channel turbulence about 0.6 u_tau, Moser, Kim & Mansour 1999)",
        "command": "python3 tests/validation/spinUpTrigger/run.py",
        "machine": benchutil.machine(load),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "cores": 1})
    benchutil.write_json(RESULT, report)
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
