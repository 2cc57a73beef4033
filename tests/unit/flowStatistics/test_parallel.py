# SPDX-License-Identifier: GPL-3.0-or-later
"""flowStatistics on 2 ranks equals serial to 1e-10.

A closed and an open turbulent-like channel (32 x 16 x 16 and 32 x 8 x 16
cells, setTurbulentChannelFlow) run 2 h/U_b (about 20 steps) with
statistics from t = 0, serial and on 2 ranks split across the wall-normal
direction (the layer sums and the face fluxes cross the processor
boundary) and, for the closed channel, across x, and on 4 ranks split in y
(two processors without a wall).  Every column of
profiles.dat, u_tau and the per-step history must agree with serial to
1e-10, relative to the scale of each quantity (velocities to max |U|,
stresses to max <u'u'>, p to max |p|).

Deliberately wrong input (the test must fail): --wrong time
compares against a serial run 1% longer in time (endTime 2.02), as a
processor layer left out of a sum would differ.
"""

from testlib import channelcase as cc
from ibmDem import channelstats as cs
from testlib import foamcase as fc

VELOCITY, STRESS = ("U", "V", "W"), ("uu", "vv", "ww", "uv", "uw", "vw", "nuDUdy", "totalStress")


def difference(a, b):
    """Largest relative difference of two profiles and of their histories."""
    ca, cb = a["prof"]["cols"], b["prof"]["cols"]
    scale = {"U": max(abs(v) for v in ca["U"]), "uu": max(abs(v) for v in ca["uu"])}
    worst = 0.0
    for col in cs.COLUMNS:
        s = scale["U"] if col in VELOCITY else scale["uu"] if col in STRESS else \
            max(abs(v) for v in ca[col])
        worst = max([worst] + [abs(x - y) / s for x, y in zip(ca[col], cb[col])])
    worst = max(worst, abs(a["prof"]["head"]["uTau"] - b["prof"]["head"]["uTau"])
                / a["prof"]["head"]["uTau"])
    for col in ("tauBottom", "uRms", "vRms", "wRms"):
        s = max(abs(v) for v in a["hist"][col])
        worst = max([worst] + [abs(x - y) / s for x, y in zip(a["hist"][col], b["hist"][col])])
    same = len(ca["y"]) == len(cb["y"]) and len(a["hist"]["time"]) == len(b["hist"]["time"])
    return worst, same


def run(name, n, top, parts=None, endTime=2.0):
    case = cc.make(name, n, top=top, endTime=endTime, averagingStart=0.0,
                   decomposition=("simple", parts) if parts else None)
    if parts:
        fc.run(case, ["decomposePar"], "decomposePar")
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=parts[0] * parts[1] * parts[2])
    else:
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    return {"prof": cs.read_profiles(cs.output_times(case)[-1][1]),
            "hist": cs.read_history(cs.output_times(case, what="history.dat")[0][1])}


def main():
    args, check = cc.start("parallel", ["time"])
    for top, n, splits in (("wall", (32, 16, 16), ((1, 2, 1), (2, 1, 1), (1, 4, 1))),
                           ("slip", (32, 8, 16), ((1, 2, 1),))):
        serial = run("channel-parallel-%s-serial" % top, n, top,
                     endTime=2.02 if args.wrong else 2.0)
        for parts in splits:
            tag = "%d%d%d" % parts
            par = run("channel-parallel-%s-%s" % (top, tag), n, top, parts)
            diff, same = difference(serial, par)
            check.that(same and diff < 1e-10, "%s top, %d ranks split %s: profiles, u_tau and "
                       "history equal serial to %.1e (bound 1e-10)"
                       % (top, parts[0] * parts[1] * parts[2], tag, diff))
    check.done()


if __name__ == "__main__":
    main()
