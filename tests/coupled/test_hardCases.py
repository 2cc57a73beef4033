#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Hard cases of the coupled solver, coarse (D/dx 6, 16 D periodic box with the
inflow and fringe of tests/validation/settlingSphere, 20 D/u_g):
- a light sphere (rho_p/rho_f 0.5) rises to a steady velocity without
  blow-up, kept in the cloud, with the heavy sphere's (1.5) terminal Re on
  the same grid within TOL_LIGHT (1%): the steady Re does not depend on the
  density ratio;
- a neutrally buoyant sphere at rest near the bottom wall under gravity
  stays at rest (exact: speed, spin and displacement below 1e-10)."""
import os

from validation.settlingSphere import run as settling
from testlib import coupledcase as cc
from testlib import foamcase as fc

# Full runs at D/dx 8 (tests/results/coupled-hard-cases.json): the light
# spheres' Re is the heavy one's to -0.06% (0.5) and -0.07% (0.3); this
# coarse case +0.14%
TOL_LIGHT = 0.01
RATIO_LIGHT = 0.5


def rest_case():
    from validation.hardCases import run as mod
    return mod.at_rest(6, 200, name="test-hardCases-atRest")


def main():
    chk = fc.Check("coupled hard cases")
    Re = {}
    for ratio in (1.5, RATIO_LIGHT):
        rec, series = settling.settle(6, 16, 20.0, ratio=ratio, name="test-hardCases")
        drift = cc.quarter_drift([r[1] for r in series])
        Re[ratio] = rec["terminal Re (mean of the last quarter)"]
        print("  ratio %.1f: Re %.2f, change from the third to the last quarter %+.2e, "
              "travel %.2f D" % (ratio, Re[ratio], drift, rec["vertical travel [D]"]))
        chk.that(not cc.blew_up(os.path.join(fc.PROJECT, rec["case"])), "ratio %g: no nan or inf in the log" % ratio)
        chk.that(len(cc.history(os.path.join(fc.PROJECT, rec["case"]))[-1][1]) == 1, "ratio %g: the sphere is kept" % ratio)
        chk.that(abs(drift) < 0.01, "ratio %g: steady velocity (mean Re of the last quarter "
                 "within 1%% of the third's)" % ratio)
    diff = Re[RATIO_LIGHT] / Re[1.5] - 1
    chk.that(abs(diff) < TOL_LIGHT, "light sphere's Re within %g%% of the heavy one's (%+.2f%%)"
             % (100 * TOL_LIGHT, 100 * diff))
    rest = rest_case()
    print("  at rest: |u_p| %.1e, |omega| %.1e, displacement %.1e, fluid |u| %.1e" % (
        rest["largest |u_p| [sqrt(g D)]"], rest["largest |omega| [sqrt(g/D)]"],
        rest["largest displacement [D]"], rest["largest fluid |u| at the end [sqrt(g D)]"]))
    chk.that(rest["particles at the end"] == 1, "at rest: the sphere is kept")
    chk.that(max(rest["largest |u_p| [sqrt(g D)]"], rest["largest |omega| [sqrt(g/D)]"],
                 rest["largest displacement [D]"]) < 1e-10, "at rest: stays at rest (1e-10)")
    chk.done()


if __name__ == "__main__":
    main()
