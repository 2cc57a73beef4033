#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A neutrally buoyant free sphere on the centreline of plane Couette flow
(walls moving at -U and +U: 0/U fixedValue, cartesian operators), D/dx 8,
H = 5 D, Re_p = 0.025: it turns at G/2 (Stokes flow) within RATE (this
run, the full run's case of tests/validation/couetteSphere: -0.16%; -0.15%
at D/dx 12, -0.035% with H = 8 D: the walls' confinement) and stays on the
centreline (symmetry): drift and speed below DRIFT and SPEED (measured:
4.3e-6 D, 6.6e-5 G D; tests/results/couette-sphere.json).

Deliberately wrong input (the test must fail): --wrong offset starts the
sphere 6e-4 D above the centreline, where the flow carries it at 6e-4 G D.
"""
import sys

from validation.couetteSphere import run as couette  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

RATE, DRIFT, SPEED = 0.005, 4e-5, 5e-4


def main():
    chk = fc.Check("couette sphere")
    wrong = sys.argv[1:] == ["--wrong", "offset"]
    rec, series = couette.couette(8, 5.0, "cartesian", name="test-couetteSphere",
                                  offset=6e-4 if wrong else 0.0)
    rate = rec["omega_z / (-G/2) (mean of the last quarter)"]
    print("  omega_z/(-G/2) = %.4f, spread %.1e, drift %.1e D, |u_p| %.1e G D"
          % (rate, rec["spread over the last quarter"], rec["largest |y - y0| / D"],
             rec["largest |u_p| / (G D)"]))
    chk.that(abs(rate - 1) < RATE, "turns at G/2 within %g%%" % (100 * RATE))
    chk.that(rec["spread over the last quarter"] < 0.005, "the rotation rate is steady (0.5%)")
    chk.that(rec["largest |y - y0| / D"] < DRIFT, "stays on the centreline (%g D)" % DRIFT)
    chk.that(rec["largest |u_p| / (G D)"] < SPEED, "does not translate (%g G D)" % SPEED)
    chk.done()


if __name__ == "__main__":
    main()
