# SPDX-License-Identifier: GPL-3.0-or-later
"""A run interrupted and restarted from its last written time continues the
same physics: the fields at the end equal those of an uninterrupted run.

Closed channel from a perturbed field at constant flow rate, so the restart
must restore the flux and the driving pressure gradient; with the generic
and with the cartesian stage operators.
- fixed time step: the restarted run must reproduce the uninterrupted one to
  round-off (1e-14 relative, U and p);
- adjustable time step: the restart must also restore deltaT and take the
  same steps to the write times (the solver counts them on the grid of the
  first start and sets the time at a write to the value its name gives, the
  value a restart reads): U and p equal to the last bit, and the same step
  times (the driving-force series' time column).
The first part runs one write interval beyond the write it restarts from
(that write removed, as if the run had been killed), so its driving-force
file already holds the rows of the redone steps: the series over both
start-time folders must still have each time once and equal the
uninterrupted run's.
"""
import os
import shutil

from testlib import foamcase as fc

n, L = (12, 12, 6), (2.0, 2.0, 1.0)


def case(name, endTime, control, operators):
    return fc.channel_case(name, n, L, nu=0.01, endTime=endTime, deltaT=0.005,
                           writeInterval=0.1, control=control, p_tol=1e-13,
                           p_solver="FFT" if operators == "cartesian" else "PCG",
                           operators=operators,
                           U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))


def gradP(c):
    """(time, driving gradient) rows of every start-time folder, in order"""
    rows = []
    for t in sorted(os.listdir(os.path.join(c, "postProcessing/drivingForce")), key=float):
        with open(os.path.join(c, "postProcessing/drivingForce", t, "drivingForce.dat")) as f:
            rows += [tuple(map(float, line.split()[:2])) for line in f if not line.startswith("#")]
    return rows


def flat(f):
    return [c for v in f for c in (v if isinstance(v, tuple) else (v,))]


def rel(a, b):
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)


def main():
    check = fc.Check("restart")
    for operators, tag, control, tolU, tolp in (
            (ops,) + c for ops in ("generic", "cartesian") for c in (
                ("fixed", "adjustTimeStep no;", 1e-14, 1e-14),
                ("adjustable", "adjustTimeStep yes; maxCo 0.8; maxDeltaT 0.02;", 0, 0))):
        print("  operators %s" % operators)
        whole = case("restart-%s-%s-whole" % (operators, tag), 0.3, control, operators)
        fc.run(whole, ["ibmDemFoam"], "ibmDemFoam")
        split = case("restart-%s-%s-split" % (operators, tag), 0.2, control, operators)
        fc.run(split, ["ibmDemFoam"], "ibmDemFoam")
        shutil.rmtree(os.path.join(split, fc.latest_time(split)))
        fc.write(split, "system/controlDict", fc.control_dict(0.3, 0.005, 0.1, control))
        fc.run(split, ["ibmDemFoam"], "ibmDemFoam.restart")

        tw, ts = fc.latest_time(whole), fc.latest_time(split)
        check.that(tw == ts, "%s: both runs end at the same time (%s, %s)" % (tag, tw, ts))
        dU = rel(flat(fc.read_internal(whole, tw, "U")), flat(fc.read_internal(split, ts, "U")))
        dp = rel(fc.read_internal(whole, tw, "p"), fc.read_internal(split, ts, "p"))
        print("  %s time step: U differs by %.2e, p by %.2e (relative)" % (tag, dU, dp))
        check.that(dU <= tolU, "%s: U after restart equals the uninterrupted run (%g)" % (tag, tolU))
        if tolp is not None:
            check.that(dp <= tolp, "%s: p after restart equals the uninterrupted run (%g)" % (tag, tolp))
        (tw_, gw), (ts_, gs) = zip(*gradP(whole)), zip(*gradP(split))
        check.that(all(b > a for a, b in zip(ts_, ts_[1:])),
                   "%s: each time once in the driving-force files after the restart" % tag)
        check.that(len(gw) == len(gs) and rel(gw, gs) <= 1e-10,
                   "%s: driving gradient history the same (%d steps)" % (tag, len(gw)))
        if tag == "adjustable":
            check.that(tw_ == ts_, "adjustable: the same steps, their times in the driving-force"
                       " series equal to its 15 digits (%d steps)" % len(tw_))
    check.done()


if __name__ == "__main__":
    main()
