#!/usr/bin/env python3
"""A run with immersed boundaries stopped and restarted from its last written
time continues the same physics: five spheres moving across the processor
and periodic boundaries (prescribedMotion) in a closed channel, 20 steps in
one run against 10 + 10 (restarted from t = 0.1), serial: the velocity field,
the spheres' positions and their hydrodynamic forces at the end are the same
to the last bit (compares two runs)."""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ibmcase as ic  # noqa: E402
import foamcase as fc  # noqa: E402
from test_parallel import SPHERES, MOTIONS, n, L  # noqa: E402


def main():
    chk = fc.Check("ibm restart")
    runs = {}
    for name in ("whole", "restarted"):
        case = ic.sphere_case("ibmRestart-" + name, n, L, SPHERES, 0.01, 1.0, 0.2, 0.01,
                              patches=fc.channel_patches(), viscous="crankNicolson",
                              motion=MOTIONS["moving"], control="", writeInterval=0.1)
        if name == "restarted":
            ctrl = os.path.join(case, "system", "controlDict")
            text = open(ctrl).read()
            open(ctrl, "w").write(text.replace("endTime 0.2;", "endTime 0.1;"))
            fc.run(case, ["ibmDemFoam"], "ibmDemFoam-first")
            open(ctrl, "w").write(text)
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        t = fc.latest_time(case)
        runs[name] = (t, open(os.path.join(case, t, "U"), "rb").read(),
                      ic.read_cloud_field(case, t, "centre"),
                      ic.read_cloud_field(case, t, "hydroForce"))
    (t1, U1, x1, F1), (t2, U2, x2, F2) = runs["whole"], runs["restarted"]
    chk.that(t1 == t2 == "0.2", "both reached t = 0.2")
    chk.that(U1 == U2, "U at t = 0.2 identical to the last bit")
    chk.that(x1 == x2 and F1 == F2 and len(F1) == 5,
             "the spheres' centres and hydrodynamic forces identical")
    chk.done()


if __name__ == "__main__":
    main()
