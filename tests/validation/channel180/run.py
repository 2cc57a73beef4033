#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The turbulent channel at Re_tau 180 (Moser, Kim & Mansour 1999), quick:
the closed channel of tutorials/ibmDemFoam/channel180 (Re_b = U_b 2h/nu =
5600, constant flow rate, 2 pi h x 2h x pi h, explicit viscous terms, maxCo
1, from setTurbulentChannelFlow) on 32 x 32 x 32 cells to 200 h/U_b, with
statistics from 50 h/U_b on (about 10 s of one core).  Checks, against
QUICK_BOUNDS (README):
  * Re_tau = u_tau h/nu over Moser, Kim & Mansour's 178.12: this coarse grid
    over-predicts it by 10% (64^3 by 3.6%, 96^3 by 0.1%);
  * the mean momentum balance of a channel at constant flow rate: the
    driving gradient G, time-averaged like the statistics, against the wall
    shear tau_w = u_tau^2 over h (G h = tau_w, whatever the grid and however
    short the average, since U_b does not change);
  * the total shear stress nu dU/dy - <u'v'> on its line tau_w (1 - y/h);
  * the turbulence sustained: the least wall-normal rms over the averaging.

    python3 tests/validation/channel180/run.py --quick [--wrong nu]

Case in tests/work/quick-channel180, no results file.  The full validation
is the tutorial's (64^3 and 96^3, 20 to 30 minutes each: its Allrun and
validate, README there).  --wrong nu runs with nu 5% high (Re_b 5333), a
defect the bounds must catch.
"""
import argparse
import sys

from testlib import channelcase as cc
from testlib import foamcase as fc
from ibmDem import channelstats as cs
from testlib import validation as vd

QUICK = dict(n=(32, 32, 32), end=200.0, averagingStart=50.0)
# quick, three seeds of the initial field: Re_tau/178.12 1.103, 1.106, 1.096;
# balance 3.5e-5, 1.1e-5, 2.3e-5 (a step's gradient against the wall shear at
# its end); stress line 0.006, 0.009, 0.013 tau_w; min v_rms 0.70-0.72 u_tau
QUICK_BOUNDS = (("Re_tau / Re_tau,MKM (178.12)", 1.07, 1.13),
                ("G h / tau_w - 1 (mean momentum balance)", -5e-4, 5e-4),
                ("total stress: largest deviation from tau_w (1 - y/h) / tau_w", 0.0, 0.05),
                ("least v_rms over the averaging / u_tau,MKM", 0.5, 1.0))


def quick(wrong):
    nu = cc.NU * (1.05 if wrong == "nu" else 1.0)
    case = cc.make(vd.quick_name("channel180"), QUICK["n"], top="wall", endTime=QUICK["end"],
                   writeInterval=QUICK["end"], averagingStart=QUICK["averagingStart"], nu=nu)
    proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    prof = cs.read_profiles(cs.output_times(case)[-1][1])
    head = prof["head"]
    # The step's gradient where the statistics sample the step (its
    # midpoint in the averaging interval), weighted by deltaT as they are
    rows = [[float(v) for v in line.split()[:2]] for line in open(
        "%s/postProcessing/drivingForce/0/drivingForce.dat" % case) if line[0] != "#"]
    sumG = sumDt = before = 0.0
    for t, G in rows:
        if t - 0.5 * (t - before) >= QUICK["averagingStart"]:
            sumG += (t - before) * G
            sumDt += t - before
        before = t
    h = head["h"]
    balance = sumG / sumDt * h / head["uTau"] ** 2 - 1 if sumDt > 0 else None
    hist = cs.read_history(cs.output_times(case, what="history.dat")[0][1])
    vrms = min(v for t, v in zip(hist["time"], hist["vRms"])
               if t >= QUICK["averagingStart"]) / cc.UTAU_MKM
    figures = (head["ReTau"] / cs.MKM_RETAU, balance, cs.stress_line_deviation(prof), vrms)
    print("channel180 quick, %d x %d x %d, to %g h/U_b, statistics from %g (%d samples, %.0f s"
          " wall): Re_tau %.2f, u_tau %.5f" % (QUICK["n"] + (QUICK["end"], QUICK["averagingStart"],
                                                head["samples"], proc.wall, head["ReTau"],
                                                head["uTau"])), flush=True)
    check = vd.Bounds("channel180 (quick)")
    for (what, low, high), value in zip(QUICK_BOUNDS, figures):
        check.within(what, value, low, high)
    check.done()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="32^3 cells to 200 h/U_b")
    ap.add_argument("--wrong", choices=["nu"], help="nu 5%% high: must fail")
    a = ap.parse_args()
    if not a.quick:
        print("run.py has the quick mode only (--quick); the full validation is the tutorial's:\n"
              "  tutorials/ibmDemFoam/channel180/Allrun [-cells \"96 96 96\"], then ./validate")
        sys.exit(2)
    quick(a.wrong)


if __name__ == "__main__":
    vd.guarded(main)
