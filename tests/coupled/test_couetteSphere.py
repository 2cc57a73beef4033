#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A neutrally buoyant free sphere on the centreline of plane Couette flow
(walls moving at -U and +U: 0/U fixedValue, cartesian operators), D/dx 8,
H = 5 D, Re_p = 0.025: it turns at G/2 (Stokes flow) within
2% (the issue's goal; the full runs of tests/validation/couetteSphere give
-0.16% at D/dx 8 and -0.15% at 12, tests/results/couette-sphere.json) and
stays on the centreline (symmetry): drift and speed below 1e-3 D and
1e-3 G D (the full runs: 4e-6 D, 7e-5 G D)."""

from validation.couetteSphere import run as couette  # noqa: E402
from testlib import foamcase as fc  # noqa: E402


def main():
    chk = fc.Check("couette sphere")
    rec, series = couette.couette(8, 5.0, "cartesian", name="test-couetteSphere")
    rate = rec["omega_z / (-G/2) (mean of the last quarter)"]
    print("  omega_z/(-G/2) = %.4f, spread %.1e, drift %.1e D, |u_p| %.1e G D"
          % (rate, rec["spread over the last quarter"], rec["largest |y - y0| / D"],
             rec["largest |u_p| / (G D)"]))
    chk.that(abs(rate - 1) < 0.02, "turns at G/2 within 2%")
    chk.that(rec["spread over the last quarter"] < 0.005, "the rotation rate is steady (0.5%)")
    chk.that(rec["largest |y - y0| / D"] < 1e-3, "stays on the centreline (1e-3 D)")
    chk.that(rec["largest |u_p| / (G D)"] < 1e-3, "does not translate (1e-3 G D)")
    chk.done()


if __name__ == "__main__":
    main()
