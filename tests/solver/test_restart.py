"""A run interrupted and restarted from its last written time continues the
same physics: the fields at the end equal those of an uninterrupted run.

Closed channel from a perturbed field with adjustable time step and constant
flow rate (so the restart must restore deltaT, the flux and the driving
pressure gradient).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import foamcase as fc

n, L = (12, 12, 6), (2.0, 2.0, 1.0)
CONTROL = "adjustTimeStep yes; maxCo 0.8; maxDeltaT 0.02;"


def case(name, endTime):
    return fc.channel_case(name, n, L, nu=0.01, endTime=endTime, deltaT=0.005,
                           writeInterval=0.1, control=CONTROL, p_tol=1e-13,
                           U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))


def gradP(c):
    rows = []
    for t in sorted(os.listdir(os.path.join(c, "postProcessing/drivingForce"))):
        with open(os.path.join(c, "postProcessing/drivingForce", t, "drivingForce.dat")) as f:
            rows += [line.split() for line in f if not line.startswith("#")]
    return rows


def main():
    check = fc.Check("restart")
    whole = case("restart-whole", 0.3)
    fc.run(whole, ["ibmDemFoam"], "ibmDemFoam")

    split = case("restart-split", 0.1)
    fc.run(split, ["ibmDemFoam"], "ibmDemFoam")
    fc.write(split, "system/controlDict", fc.control_dict(0.3, 0.005, 0.1, CONTROL))
    fc.run(split, ["ibmDemFoam"], "ibmDemFoam.restart")

    tw, ts = fc.latest_time(whole), fc.latest_time(split)
    check.that(tw == ts, "both runs end at the same time (%s, %s)" % (tw, ts))
    for field in ("U", "p"):
        a = fc.read_internal(whole, tw, field)
        b = fc.read_internal(split, ts, field)
        flat = lambda f: [c for v in f for c in (v if isinstance(v, tuple) else (v,))]
        a, b = flat(a), flat(b)
        diff = max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
        print("  %s: max relative difference %.2e" % (field, diff))
        check.that(diff < 1e-12, "%s after restart equals the uninterrupted run" % field)
    gw, gs = gradP(whole), gradP(split)
    same = len(gw) == len(gs) and all(abs(float(x[1]) - float(y[1])) <= 1e-10 * abs(float(x[1]))
                                      for x, y in zip(gw, gs))
    check.that(same, "driving gradient history identical (%d steps)" % len(gw))
    check.done()


if __name__ == "__main__":
    main()
