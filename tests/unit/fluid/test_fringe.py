#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The fringe region (src/fluid/fringeRegion) of a periodic box.

A triply periodic box (32 x 16 x 8 cells) at constant flow rate U = 1 starts
with the shear wave u = U + A sin(2 pi y/L_y) e_x (A = 0.5), an exact solution
whose amplitude decays as exp(-nu k^2 t) (no convection acts on it).  With a
fringe slab over x in [3, 4) of the box [0, 4) driven to U, after 20 steps:
- in the cells where the fringe's weight is 1 the wave is gone: |u - U| below
  1e-3 A (only the projection moves the velocity off U there);
- without the fringe the same case keeps the wave, whose amplitude decays as
  exp(-nu k^2 t) to 1% (so the removal is the fringe's doing);
- the bulk velocity stays U to 1e-10;
and bad fringe input (a length beyond the box, a missing U) stops with a
FatalError naming the keyword, with nothing written."""
import math
import os

from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402

n = (32, 16, 8)
L = (4.0, 2.0, 1.0)
A, NU, DT, STEPS = 0.5, 0.01, 0.01, 20
FRINGE = "active yes; direction 0; start 3; length 1; rampLength 0.25; U (1 0 0);\n"


def make(name, fringe):
    patches = ic.periodic_patches()
    case = fc.new_case(name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(STEPS * DT, DT))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution("crankNicolson", 1e-12, "FFT", "FFT",
                                                       "cartesian"))
    fc.constant_dicts(case, NU, ("flowRate", 1.0))
    U = [(1 + A * math.sin(2 * math.pi * y / L[1]), 0.0, 0.0)
         for (x, y, z) in fc.cell_centres(n, L)]
    fc.write_fields(case, patches, U=fc.vector_list(U))
    if fringe:
        fc.write(case, "constant/fringeProperties", fringe)
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def main():
    chk = fc.Check("fringe")
    case = make("fringe", FRINGE)
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    centres = fc.cell_centres(n, L)
    h = L[0] / n[0]
    core = [abs(u[0] - 1) for u, c in zip(U, centres) if 3.25 < c[0] < 3.75]
    chk.that(max(core) < 1e-3 * A, "fringe core: max |u - U| = %.2g A" % (max(core) / A))
    plain = make("fringeNone", None)
    fc.run(plain, ["ibmDemFoam"], "ibmDemFoam")
    decay = math.exp(-NU * (2 * math.pi / L[1]) ** 2 * float(t))
    U0 = fc.read_internal(plain, t, "U")
    amp = 2 * sum((u[0] - 1) * math.sin(2 * math.pi * c[1] / L[1])
                  for u, c in zip(U0, centres)) / len(U0)
    chk.that(abs(amp / (A * decay) - 1) < 0.01,
             "without the fringe the wave stays: amplitude %.5f of exp(-nu k^2 t)"
             % (amp / (A * decay)))
    ub = [float(l.split()[4]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    chk.that(len(ub) == STEPS and max(abs(u - 1) for u in ub) < 1e-10,
             "bulk velocity held: %d steps" % len(ub))
    for i, (bad, words) in enumerate((
            (FRINGE.replace("length 1;", "length 5;"), ["fringeProperties", "length", "(0, 4)"]),
            (FRINGE.replace(" U (1 0 0);", ""), ["fringeProperties", "U"]))):
        case = make("fringeBad-%d" % i, bad)
        before = fc.tree(case)
        proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam", check=False)
        err = fc.fatal_error(proc.stdout)
        after = fc.tree(case, skip=("log.ibmDemFoam",))
        chk.that(proc.returncode != 0 and all(w in err for w in words) and before == after,
                 "bad input %d: FatalError naming %s, nothing written" % (i, words))
    chk.done()


if __name__ == "__main__":
    main()
