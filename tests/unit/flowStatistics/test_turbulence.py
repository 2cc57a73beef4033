# SPDX-License-Identifier: GPL-3.0-or-later
"""A coarse, short turbulent channel: the turbulence sustains and the total
shear stress follows its straight line.

Closed channel (Re_b = U_b 2h/nu = 5600, 32 x 32 x 32 cells on
2 pi h x 2h x pi h) and open channel (free-slip top, depth h, U_b h/nu =
2800, 32 x 16 x 32), both from setTurbulentChannelFlow, run to
t = 120 h/U_b with statistics from t = 60.  Checks, from what a run this
coarse and short can honestly show:
  * turbulence sustained: the wall-normal rms about the plane means,
    averaged over the height, stays above 0.2 u_tau (u_tau of MKM's
    Re_tau = 178.12) over the whole averaging interval: developed channel
    turbulence has about 0.6 u_tau, a laminarising flow decays towards 0;
  * stress balance: in a statistically steady state the plane- and
    time-averaged momentum balance makes nu dU/dy - <u'v'> equal to
    tau_w (1 - y/h); over 60 h/U_b its largest deviation must be below
    0.1 tau_w (the unsteady remainder of a short average);
  * the profiles are written with their header and u_tau is positive.

Deliberately wrong inputs (each must make the test fail):
  --wrong reynolds   Re_b = 1000 (nu x 5.6): the flow laminarises;
  --wrong averaging  statistics over the last 1 h/U_b only: far from
                     converged, the unsteady remainder breaks the line.
"""

from testlib import channelcase as cc
from ibmDem import channelstats as cs
from testlib import foamcase as fc

VRMS_FLOOR, STRESS_BOUND = 0.2, 0.1


def main():
    args, check = cc.start("turbulence", ["reynolds", "averaging"])
    nu = cc.NU * (5.6 if args.wrong == "reynolds" else 1)
    start = 119.0 if args.wrong == "averaging" else 60.0

    for top, n in (("wall", (32, 32, 32)), ("slip", (32, 16, 32))):
        case = cc.make("channel-turbulence-%s" % top, n, top=top, endTime=120.0,
                       writeInterval=60.0, averagingStart=start, nu=nu)
        proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        times = cs.output_times(case)
        check.that([t for t, _ in times] == [120.0],
                   "%s top: profiles written at t = 120 only (none before averaging)" % top)
        prof = cs.read_profiles(times[-1][1])
        head = prof["head"]
        check.that(head["channel"] == ("closed" if top == "wall" else "open")
                   and len(prof["cols"]["y"]) == n[1] and head["uTau"] > 0,
                   "%s top: %s channel, %d layers, u_tau %.4f" % (top, head["channel"], n[1],
                                                                 head["uTau"]))
        hist = cs.read_history(cs.output_times(case, what="history.dat")[0][1])
        vrms = min(v for t, v in zip(hist["time"], hist["vRms"]) if t >= 60.0) / cc.UTAU_MKM
        check.that(vrms > VRMS_FLOOR, "%s top: min v_rms over t >= 60 is %.3f u_tau > %.1f"
                   % (top, vrms, VRMS_FLOOR))
        dev = cs.stress_line_deviation(prof)
        check.that(dev < STRESS_BOUND, "%s top: total stress within %.3f tau_w of "
                   "tau_w (1 - y/h) (bound %.2f); Re_tau %.1f, wall %.0f s"
                   % (top, dev, STRESS_BOUND, head["ReTau"], proc.wall))
    check.done()


if __name__ == "__main__":
    main()
