#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""constant/couplingProperties chooses what ibmDemFoam solves.  In a closed
channel with five spheres (those of test_parallel), free in the cloud's
dictionary:
- mode dem: the particles alone, the same to the last bit as demFoam on the
  same case (positions and velocities after 30 steps), no fluid written;
- mode fluid: the fluid alone, U byte for byte that of a run whose
  immersedBoundaryProperties say active no, no cloud written;
- mode fixedBed: byte for byte the coupled run of a cloud with holdAll yes;
- the release: fixedBed for 10 steps, then coupled from the written time:
  the spheres stay at rest and in place while held, then move;
and each mode's log reports the step time by part (fluid, forcing,
particle equations, DEM) as far as it solves them."""
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from unit.immersedBoundary.test_parallel import SPHERES, n, L  # noqa: E402

PARTS = ("explicit terms", "immersed-boundary forcing", "particle equations", "DEM")


def case_for(name, mode, endTime=0.3, ibm=None, motion=""):
    case = ic.sphere_case("modes-" + name, n, L, SPHERES, 0.01, 1.0, endTime, 0.01,
                          patches=fc.channel_patches(), viscous="crankNicolson", control="",
                          writeInterval=0.1, ibm=ibm)
    fc.write(case, "constant/particlesProperties", ic.free_particles_dict(extra=motion))
    if mode:
        fc.write(case, "constant/couplingProperties", "mode %s;\n" % mode)
    return case


def state(case, t):
    return [ic.read_cloud_field(case, t, f) for f in ("id", "centre", "U", "omega")]


def parts(case):
    text = open(os.path.join(case, "log.ibmDemFoam")).read()
    return [p for p in PARTS if "    %s: " % p in text]


def main():
    chk = fc.Check("coupling modes")

    dem = case_for("dem", "dem")
    fc.run(dem, ["ibmDemFoam"], "ibmDemFoam")
    ref = case_for("demFoam", None)
    fc.run(ref, ["demFoam"], "demFoam")
    ids, x = state(dem, "0.3")[:2]
    moved = max(abs(a - b) for a, b in zip(x[ids.index(0)], SPHERES[0][:3]))
    chk.that(state(dem, "0.3") == state(ref, "0.3") and moved > 0.01,
             "dem: particles after 30 steps identical to demFoam's (sphere 0 moved %.3g)"
             % moved)
    chk.that(not os.path.exists(os.path.join(dem, "0.3", "U")), "dem: no fluid written")
    chk.that(parts(dem) == ["DEM"], "dem: step time of %s" % parts(dem))

    fluid = case_for("fluid", "fluid", 0.1)
    fc.run(fluid, ["ibmDemFoam"], "ibmDemFoam")
    off = case_for("ibmOff", None, 0.1, ibm=ic.ibm_dict(active="no"))
    fc.run(off, ["ibmDemFoam"], "ibmDemFoam")
    same = all(open(os.path.join(fluid, "0.1", f), "rb").read()
               == open(os.path.join(off, "0.1", f), "rb").read() for f in ("U", "p", "phi"))
    chk.that(same, "fluid: U, p, phi byte for byte those with the immersed boundaries off")
    chk.that(not os.path.exists(os.path.join(fluid, "0.1", "lagrangian")),
             "fluid: no cloud written")
    chk.that(parts(fluid) == ["explicit terms"], "fluid: step time of %s" % parts(fluid))

    fixed = case_for("fixedBed", "fixedBed", 0.1)
    fc.run(fixed, ["ibmDemFoam"], "ibmDemFoam")
    held = case_for("holdAll", "coupled", 0.1, motion="holdAll yes;")
    fc.run(held, ["ibmDemFoam"], "ibmDemFoam")
    same = all(open(os.path.join(fixed, "0.1", f), "rb").read()
               == open(os.path.join(held, "0.1", f), "rb").read() for f in ("U", "p"))
    chk.that(same and state(fixed, "0.1") == state(held, "0.1")
             and ic.read_cloud_field(fixed, "0.1", "hydroForce")
             == ic.read_cloud_field(held, "0.1", "hydroForce"),
             "fixedBed: fields, particles and forces byte for byte those of holdAll yes")

    release = case_for("release", "fixedBed", 0.1)
    fc.run(release, ["ibmDemFoam"], "ibmDemFoam-fixedBed")
    ids, x0, U0 = state(release, "0.1")[:3]
    still = max(abs(a - b) for i, p in zip(ids, x0) for a, b in zip(p, SPHERES[int(i)][:3]))
    chk.that(still < 1e-12 and all(c == 0 for u in U0 for c in u),
             "fixedBed: spheres in place (|dx| %.2g) and at rest" % still)
    ctrl = os.path.join(release, "system", "controlDict")
    text = open(ctrl).read()
    open(ctrl, "w").write(text.replace("endTime 0.1;", "endTime 0.2;"))
    fc.write(release, "constant/couplingProperties", "mode coupled;\n")
    fc.run(release, ["ibmDemFoam"], "ibmDemFoam")
    x1, U1 = state(release, "0.2")[1:3]
    speed = max(max(abs(c) for c in u) for u in U1)
    chk.that(speed > 1e-3 and len(x1) == 5, "released: the spheres move (max |u| %.3g)" % speed)
    chk.that(parts(release) == list(PARTS), "coupled: step time of %s" % parts(release))
    chk.done()


if __name__ == "__main__":
    main()
