#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Free spheres on 2 ranks equal the serial run: a closed channel (32 x 24 x
16 cells, D/dx = 6) driven at U_b = 1 with five free spheres (density ratio
2, settling under g while the flow carries them): one on the processor
boundary of the x split, one across the periodic seams in x and z, one a
hundredth of D above the bottom wall (it lands), two a tenth of D apart (they
collide).  After 100 coupled steps the velocity field, and every sphere's
position, velocity, spin and hydrodynamic force, agree with the serial run
to TOL relative (of their largest values; measured: up to 4.1e-13, the
hydrodynamic force on the y split), split in x, y and z, and in
four along x (boxes 1.33 D wide: each processor exchanges with its two
neighbours only, not with the one across); no sphere is lost and sphere 0
has crossed the processor boundary."""

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from unit.immersedBoundary.test_parallel import n, L, D, SPHERES as HELD  # noqa: E402

# Those of test_parallel, sphere 0 just before the processor boundary of the
# x split (x = 2), which it crosses
SPHERES = [(1.95,) + HELD[0][1:]] + HELD[1:]
TOL = 1e-11


def run(split):
    name = "coupledParallel-%s" % ("serial" if not split else "".join(map(str, split)))
    case = ic.sphere_case(name, n, L, SPHERES, 0.01, 1.0, 1.0, 0.01,
                          patches=fc.channel_patches(), viscous="crankNicolson",
                          control="", decomposition=("simple", split) if split else None)
    fc.write(case, "constant/particlesProperties", ic.free_particles_dict())
    fc.write(case, "constant/couplingProperties", "mode coupled;\n")
    if split:
        fc.run(case, ["decomposePar"], "decomposePar")
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=split[0] * split[1] * split[2])
        fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
    else:
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    t = fc.latest_time(case)
    return t, fc.read_internal(case, t, "U"), ic.cloud_state(case, t)


def main():
    chk = fc.Check("coupled parallel")
    t0, U0, S0 = run(None)
    x0 = S0[0][0][0]
    chk.that(float(t0) == 1.0 and len(S0) == 5 and x0 > 2.0 + D / 2,
             "serial: 100 steps, 5 spheres, sphere 0 from x = 1.95 to %.3f" % x0)
    um = max(abs(c) for u in U0 for c in u)
    for split in ((2, 1, 1), (1, 2, 1), (1, 1, 2), (4, 1, 1)):
        t, U, S = run(split)
        du = max(abs(a - b) for u, v in zip(U, U0) for a, b in zip(u, v)) / um
        worst = []
        for k, what in enumerate(("centre", "U", "omega", "hydroForce")):
            m = max(abs(c) for s in S0.values() for c in s[k])
            d = max(abs(a - b) for i in S0 for a, b in zip(S.get(i, ((1e9,) * 3,) * 4)[k],
                                                          S0[i][k])) / m
            worst.append("%s %.2g" % (what, d))
            ok = d < TOL
            chk.that(t == t0 and set(S) == set(S0) and ok,
                     "split %s: |d%s|/max = %.2g" % (split, what, d))
        chk.that(t == t0 and len(U) == len(U0) and du < TOL,
                 "split %s: |dU|/max|U| = %.2g" % (split, du))
    chk.done()


if __name__ == "__main__":
    main()
