#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Galilean invariance of the forcing at a cell Reynolds number like TO1's:
a sphere of given motion carried across the grid feels the drag of the same
sphere held in the same relative stream (exact for the equations).

The set-up of tests/validation/galileanSettling --given (units D, u_g of
Ga 28.37): one sphere in a triply periodic cube of 5.4 D, D/dx 5; held in a
stream of 0.64 u_g along x, against moving at U = 2.5 u_g along z in the
stream (0.64, 0, 2.5), so that the stream relative to the sphere is the
same.  The cell Reynolds number of the motion, U dx/nu, is 14.2 (TO1's
spheres cross its D/dx-5 grid at about 4 u_g: 23).  The drags are the
driving gradient times the box volume over the last quarter of 30 D/u_g.

The moving sphere's drag is within BOUND of the held one's.  Measured with
the default RK3 convection fourthOrder: +3.1% (linear: +19.0%; the
validation's linear rows: +5.6% at 1 u_g and +32% at 4 u_g at D/dx 5, +12%
at 4 u_g at D/dx 8): the central convection carries the pattern the forcing
leaves around the sphere with a lag (its dispersion), which grows with the
cell Reynolds number and falls with the order of the face interpolation.

The sphere of given motion takes the forcing's force alone: the free
sphere's inner-fluid integral (its moving volume) and virtual mass are not
in its equation; tests/coupled/test_galileanSettling holds those against
the same free sphere in fluid at rest.

Deliberately wrong input (the test must fail):
  --wrong kernel      the moving sphere with the peskin4 kernel, the held
                      one with roma3: +15.7%;
  --wrong retraction  the moving sphere's markers on its surface
                      (retraction 0): +16.4%.
"""
import argparse

from testlib import foamcase as fc  # noqa: E402
from validation.galileanSettling import run as galilean  # noqa: E402

U, RES, T = 2.5, 5, 30.0
BOUND = 0.06        # measured +3.1% (fourthOrder)
WRONG = {"kernel": {"kernel": "peskin4"}, "retraction": {"retraction": 0.0}}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--wrong", choices=sorted(WRONG))
    wrong = parser.parse_args().wrong
    chk = fc.Check("Galilean given motion")
    r = galilean.given(U, RES, T, name="test-galileanGiven",
                       moving=WRONG[wrong] if wrong else None)
    held = r["drag, held [rho u_g^2 D^2]"]
    moving = r["drag, moving with the stream [rho u_g^2 D^2]"]
    err = moving / held - 1
    cellRe = U / RES * galilean.GA
    print("  cell Re %.1f: drag held %.4f, moving %.4f rho u_g^2 D^2, %+.1f%%, %.0f s"
          % (cellRe, held, moving, 100 * err, r["wall time [s]"]))
    chk.that(10 <= cellRe <= 20, "the cell Reynolds number U dx/nu %.1f is TO1's range" % cellRe)
    chk.that(abs(err) < BOUND, "moving drag within %g%% of the held one's (%+.1f%%)"
             % (100 * BOUND, 100 * err))
    chk.done()


if __name__ == "__main__":
    main()
