#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Immersed boundaries on 2 ranks equal the serial run: a closed channel
(32 x 24 x 16 cells, D/dx = 6) with five spheres, one on the processor
boundary, one across the periodic seams in x and z, one a hundredth of D from
the bottom wall, and two a tenth of D apart.  After 100 steps the velocity
field and every sphere's hydrodynamic force agree with the serial run to
TOL_U and TOL_F relative (of their largest values; measured: 1.2e-14 and
1.5e-12, the sums over the markers in another order), split in x, y and
z, with the spheres held fixed and with them moving across the processor
and periodic boundaries (prescribedMotion)."""

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

n = (32, 24, 16)
h = 0.125
L = tuple(x * h for x in n)
D = 0.75
SPHERES = [(2.0, 1.2, 1.0, D), (0.1, 1.5, 0.3, D), (3.0, D / 2 + 0.01, 1.0, D),
           (1.0, 2.0, 1.0, D), (1.0 + 1.1 * D, 2.0, 1.0, D)]
TOL_U, TOL_F = 1e-12, 2e-11
MOTIONS = {"fixed": "holdAll yes;",
           "moving": "prescribedMotion { U (0.5 0 0.3); omega (0 0 2); }"}


def result(case):
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    ids = ic.read_cloud_field(case, t, "id")
    F = dict(zip(ids, ic.read_cloud_field(case, t, "hydroForce")))
    x = dict(zip(ids, ic.read_cloud_field(case, t, "centre")))
    return t, U, F, x


def main():
    chk = fc.Check("ibm parallel")
    for motion, text in MOTIONS.items():
        ref = None
        for split in (None, (2, 1, 1), (1, 2, 1), (1, 1, 2)):
            name = "ibmParallel-%s-%s" % (motion, "serial" if not split else
                                          "".join(map(str, split)))
            case = ic.sphere_case(name, n, L, SPHERES, 0.01, 1.0, 1.0, 0.01,
                                  patches=fc.channel_patches(), viscous="crankNicolson",
                                  motion=text, control="",
                                  decomposition=("simple", split) if split else None)
            if split:
                fc.run(case, ["decomposePar"], "decomposePar")
                fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=2)
                fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
            else:
                fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
            t, U, F, x = result(case)
            if ref is None:
                ref = (t, U, F, x)
                moved = max(abs(a - b) for a, b in zip(x[0.0], SPHERES[0][:3]))
                chk.that(float(t) == 1.0 and len(F) == 5,
                         "%s serial: 100 steps, 5 spheres (sphere 0 moved %.3g)" % (motion, moved))
                continue
            t0, U0, F0, _ = ref
            um = max(abs(c) for u in U0 for c in u)
            fm = max(abs(c) for f in F0.values() for c in f)
            du = max(abs(a - b) for u, v in zip(U, U0) for a, b in zip(u, v)) / um
            df = max(abs(a - b) for i in F0 for a, b in zip(F.get(i, (1e9,) * 3), F0[i])) / fm
            chk.that(t == t0 and len(U) == len(U0) and set(F) == set(F0)
                     and du < TOL_U and df < TOL_F,
                     "%s, split %s: |dU|/max|U| = %.2g, |dF|/max|F| = %.2g"
                     % (motion, split, du, df))
    chk.done()


if __name__ == "__main__":
    main()
