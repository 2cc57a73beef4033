#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A run with immersed boundaries stopped and restarted from its last written
time continues the same physics: five spheres in a closed channel, moving
across the periodic boundaries (prescribedMotion), or free (mode coupled:
settling, carried by the flow, colliding with each other and the wall), 20
steps in one run against 10 + 10 (restarted from t = 0.1), serial: the
velocity field, the spheres' positions, velocities, spins and hydrodynamic
forces at the end are the same to the last bit (compares two runs)."""
import os
import shutil

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from test_parallel import SPHERES, MOTIONS, n, L  # noqa: E402


def compare(chk, motion):
    runs = {}
    for name in ("whole", "restarted"):
        case = ic.sphere_case("ibmRestart-%s-%s" % (motion, name), n, L, SPHERES, 0.01, 1.0,
                              0.2, 0.01, patches=fc.channel_patches(), viscous="crankNicolson",
                              motion=MOTIONS.get(motion, ""), control="", writeInterval=0.1)
        if motion == "free":
            fc.write(case, "constant/particlesProperties", ic.free_particles_dict())
            fc.write(case, "constant/couplingProperties", "mode coupled;\n")
        if name == "restarted":
            ctrl = os.path.join(case, "system", "controlDict")
            text = open(ctrl).read()
            open(ctrl, "w").write(text.replace("endTime 0.2;", "endTime 0.1;"))
            fc.run(case, ["ibmDemFoam"], "ibmDemFoam-first")
            open(ctrl, "w").write(text)
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        t = fc.latest_time(case)
        runs[name] = (t, open(os.path.join(case, t, "U"), "rb").read(),
                      ic.cloud_state(case, t))
    (t1, U1, S1), (t2, U2, S2) = runs["whole"], runs["restarted"]
    moved = max(abs(a - b) for a, b in zip(S1[0][0], SPHERES[0][:3]))
    chk.that(t1 == t2 == "0.2", "%s: both reached t = 0.2" % motion)
    chk.that(U1 == U2, "%s: U at t = 0.2 identical to the last bit" % motion)
    chk.that(S1 == S2 and len(S1) == 5 and moved > 0.01,
             "%s: the spheres' centres, velocities, spins and hydrodynamic forces"
             " identical (sphere 0 moved %.3g)" % (motion, moved))


def main():
    chk = fc.Check("ibm restart")
    for motion in ("moving", "free"):
        compare(chk, motion)
    chk.done()


if __name__ == "__main__":
    main()
