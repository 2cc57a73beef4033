#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A heavy sphere settling at Ga = 144, rho_p/rho_f = 1.5 (Uhlmann & Dusek
2014: Re = 185.08), D/dx 8 in the 5.34 x 16 x 5.34 D periodic box with the
inflow and fringe of tests/validation/settlingSphere, 20 D/u_g.  The
terminal Re within TOL of 185.08 (TOL from the full runs,
tests/results/settling-sphere.json), steady, the sphere kept.  The path is
not quite straight: a slow spiral grows from the start (0.05 D of lateral
drift here; README); the check catches a run-away (0.25 D).  At D/dx 6 the
spiral reaches 0.27 D in 20 D/u_g, with the inner-fluid integral over the
moving volume as with the rigid inner fluid: the sphere there is as big as
one of Ga 155, the path's first bifurcation, with the forcing's width."""
import os

from validation.settlingSphere import run as settling  # noqa: E402
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

# The full runs give -7.4% at D/dx 6, -4.5% at D/dx 8 (31.5 D/u_g;
# tests/results/settling-sphere.json): the error of the grid, within TOL
TOL = 0.06


def main():
    chk = fc.Check("settling sphere")
    rec, series = settling.settle(8, 16, 20.0, name="test-settlingSphere")
    drift = cc.quarter_drift([r[1] for r in series])
    Re = rec["terminal Re (mean of the last quarter)"]
    err = Re / settling.RE_REF - 1
    print("  Re %.2f (%+.2f%% from %.2f), change over the last quarters %+.1e, lateral drift "
          "%.1e D, %.0f s" % (Re, 100 * err, settling.RE_REF, drift,
             rec["largest lateral drift [D]"], rec["wall time [s]"]))
    chk.that(not cc.blew_up(os.path.join(fc.PROJECT, rec["case"])), "no nan or inf in the log")
    chk.that(len(cc.history(os.path.join(fc.PROJECT, rec["case"]))[-1][1]) == 1, "the sphere is kept")
    chk.that(abs(err) < TOL, "terminal Re within %g%% of 185.08" % (100 * TOL))
    chk.that(abs(drift) < 0.01, "steady (mean Re of the last quarter within 1% of the third's)")
    chk.that(rec["largest lateral drift [D]"] < 0.25, "no lateral run-away (drift < 0.25 D)")
    chk.done()


if __name__ == "__main__":
    main()
