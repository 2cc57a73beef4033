#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A heavy sphere settling at Ga = 144, rho_p/rho_f = 1.5 (Uhlmann & Dusek
2014: Re = 185.08), D/dx 8 in the 5.34 x 16 x 5.34 D periodic box with the
inflow and fringe of tests/validation/settlingSphere, 20 D/u_g.  The
terminal Re within the band below 185.08 (from the full runs,
tests/results/settling-sphere.json), steady, the sphere kept.  The path is
not quite straight: a slow spiral grows from the start (0.05 D of lateral
drift here; README); the check catches a run-away (0.25 D).

The band: Re between 2.5% and 0.7% below 185.08.  This run gives -1.26%
with the default RK3 convection fourthOrder; its full runs converge to the
reference from below at the default retraction 0.3 (-1.19% and -0.97% at
D/dx 8 and 12; linear: -7.5%, -4.2%, -3.1% and -3.0% at D/dx 6, 8, 12 and
16, and -4.4% here), so a D/dx-8 run above -0.7% has a changed forcing, and
one below -2.5% (1.2 points under this run) the dispersion of a lower-order
convection or a grid error like D/dx 6's.

At D/dx 6 the
spiral reaches 0.27 D in 20 D/u_g, with the inner-fluid integral over the
moving volume as with the rigid inner fluid: the sphere there is as big as
one of Ga 155, the path's first bifurcation, with the forcing's width.

Deliberately wrong input (the test must fail): --wrong retraction runs the
sphere with the markers retracted by 0.5 dx (+4.1% here).
"""
import argparse
import os

from validation.settlingSphere import run as settling  # noqa: E402
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

# The error against 185.08 (tests/results/settling-sphere.json; the band
# in the docstring)
BAND = (-0.025, -0.007)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--wrong", choices=("retraction",))
    wrong = parser.parse_args().wrong
    chk = fc.Check("settling sphere")
    rec, series = settling.settle(8, 16, 20.0, name="test-settlingSphere",
                                  retraction=0.5 if wrong else 0.3)
    drift = cc.quarter_drift([r[1] for r in series])
    Re = rec["terminal Re (mean of the last quarter)"]
    err = Re / settling.RE_REF - 1
    print("  Re %.2f (%+.2f%% from %.2f), change over the last quarters %+.1e, lateral drift "
          "%.1e D, %.0f s" % (Re, 100 * err, settling.RE_REF, drift,
             rec["largest lateral drift [D]"], rec["wall time [s]"]))
    chk.that(not cc.blew_up(os.path.join(fc.PROJECT, rec["case"])), "no nan or inf in the log")
    chk.that(len(cc.history(os.path.join(fc.PROJECT, rec["case"]))[-1][1]) == 1, "the sphere is kept")
    chk.that(BAND[0] < err < BAND[1], "terminal Re %+.2f%% from 185.08, within %+g%% to %+g%%"
             % (100 * err, 100 * BAND[0], 100 * BAND[1]))
    chk.that(abs(drift) < 0.01, "steady (mean Re of the last quarter within 1% of the third's)")
    chk.that(rec["largest lateral drift [D]"] < 0.25, "no lateral run-away (drift < 0.25 D)")
    chk.done()


if __name__ == "__main__":
    main()
