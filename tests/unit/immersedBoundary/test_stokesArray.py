#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stokes flow through a simple-cubic array of fixed spheres against Zick &
Homsy (1982), K = 7.442 at solid fraction 0.216 (the short version of
tests/validation/stokesArray; tests/results/stokes-array.json holds the full
runs): with markers retracted by 0.3 dx, K is within 14% at D/dx = 8.2 and
within 6.5% at D/dx = 11.9 (the full runs: +12.8% and +5.6%, then +2.9% at
15.6), the error falls with an observed order of at least 1.5 (full runs:
2.2, 2.3), and the markers on the surface (no retraction) overestimate K
more (full run: +63% at 8.2).  In each run the drag from the markers' forces
equals the driving pressure gradient times the box volume to BALANCE (the
momentum balance of the flow-rate controlled step, to round-off: measured
1.7e-15 and 1.3e-14)."""
import math

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

K_REF = 7.442
BALANCE = 1e-12


def main():
    chk = fc.Check("stokes array")
    errors = []
    for resolution, bound in ((8, 0.14), (12, 0.065)):
        K, dx, cells, steps, wall, bal = ic.stokes_case(
            0.216, resolution, 0.3, name="ibmStokes-%d" % resolution)
        err = K / K_REF - 1
        errors.append((dx, err))
        chk.that(abs(err) < bound, "retraction 0.3, D/dx %.2f: K = %.4f, error %+.2f%% "
                 "(bound %g%%)" % (dx, K, 100 * err, 100 * bound))
        chk.that(bal < BALANCE, "D/dx %.2f: drag = driving gradient x volume (%.2g, bound %g)"
                 % (dx, bal, BALANCE))
    (d1, e1), (d2, e2) = errors
    p = math.log(abs(e1) / abs(e2)) / math.log(d2 / d1)
    chk.that(p >= 1.5, "observed order %.2f (at least 1.5)" % p)
    K0, dx, _, _, _, bal = ic.stokes_case(0.216, 8, 0.0, name="ibmStokes-surface")
    chk.that(K0 / K_REF - 1 > errors[0][1],
             "markers on the surface, D/dx %.2f: error %+.1f%% above the retracted %+.1f%%"
             % (dx, 100 * (K0 / K_REF - 1), 100 * errors[0][1]))
    chk.done()


if __name__ == "__main__":
    main()
