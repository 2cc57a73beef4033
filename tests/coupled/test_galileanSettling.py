#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A free sphere (Ga 28.37, rho_p/rho_f 2.5, TO1's) settling in a stream of
4 u_g along x, D/dx 5 (the short version of tests/validation/galileanSettling):
its particle equation with the inner-fluid integral must give the settling
velocity of the same equation with Uhlmann's rigid inner fluid, which is
exact for a sphere's interior moving as a rigid body.  Both share the
forcing and its Galilean error, so the reference is free of it.  With the
integral taken over the cells of the stage's start (a fixed volume, not the
moving one) the sphere settled 31% slower than with the rigid inner fluid
here (50% slower than at rest in the fluid at virtual mass 3).

Against the exact reference, the same sphere settling in fluid at rest
(U_x = 0: Galilean invariance), the settling velocity with the integral is
within GALILEAN: measured -5.6% with the default RK3 convection fourthOrder
(-6.6% over 30 D/u_g in tests/results/galilean-settling.json), the
convection's dispersion at the cell Reynolds number 23 of the motion
(tests/coupled/test_galileanGiven bounds it for a sphere of given motion);
convection linear gave -21.5%, the fixed volume -50%.
"""
import os

from testlib import foamcase as fc  # noqa: E402
from validation.galileanSettling import run as galilean  # noqa: E402

UX, RES, VM, T = 4.0, 5, 1.0, 20.0
TOL = 0.05          # the fixed volume was off by 31%
GALILEAN = 0.10     # linear: -21.5%, the fixed volume: -50%


def main():
    chk = fc.Check("Galilean settling")
    v = {}
    for inner in ("rigid", "integral"):
        r = galilean.settle(UX, RES, VM, 1.0, T, inner, name="test-galileanSettling")
        v[inner] = r["settling velocity [u_g] (mean of the last quarter)"]
        print("  inner fluid %s: settling velocity %.4f u_g, u_x %.3f u_g, %.0f s"
              % (inner, v[inner], r["sphere's u_x [u_g]"], r["wall time [s]"]))
        chk.that(abs(r["sphere's u_x [u_g]"] - UX) < 0.2,
                 "inner fluid %s: the sphere moves with the stream (u_x within 0.2 u_g)"
                 % inner)
    err = v["integral"] / v["rigid"] - 1
    print("  integral against rigid: %+.1f%%" % (100 * err))
    chk.that(abs(err) < TOL, "the inner-fluid integral settles at the rigid inner fluid's "
             "velocity within %g%%" % (100 * TOL))
    r = galilean.settle(0.0, RES, VM, 1.0, T, "integral", name="test-galileanSettling")
    rest = r["settling velocity [u_g] (mean of the last quarter)"]
    err = v["integral"] / rest - 1
    print("  in fluid at rest: settling velocity %.4f u_g, %.0f s; carried at %g u_g: %+.1f%%"
          % (rest, r["wall time [s]"], UX, 100 * err))
    chk.that(abs(err) < GALILEAN, "carried at %g u_g, the sphere settles at its velocity in "
             "fluid at rest within %g%%" % (UX, 100 * GALILEAN))
    chk.done()


if __name__ == "__main__":
    main()
