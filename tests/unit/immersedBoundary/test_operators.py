#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The forcing in both operator paths, and switched off.

- `operators generic` (fvm/fvc, FFT solves) and `cartesian` (convection
  linear, the generic path's Gauss linear) give the same
  velocity field and hydrodynamic forces to 1e-10 relative after 20 steps of a
  closed channel with five fixed spheres (one touching the wall, two a tenth
  of D apart), with Crank-Nicolson and with explicit viscous terms;
- `active no` in constant/immersedBoundaryProperties is the fluid solver alone:
  the fields written are byte for byte those of the case without the file;
- the forcing does its work: the velocity left at the markers after the last
  pass (the log's residual) falls with the number of passes, and is below 5%
  of the bulk velocity with 2 passes.
"""
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

n = (32, 24, 16)
h = 0.125
L = tuple(x * h for x in n)
D = 0.75
SPHERES = [(2.0, D / 2, 1.0, D), (0.6, 1.5, 0.5, D),
           (1.0 + 0.5 * D, 2.0, 1.0, D), (1.0 + 1.6 * D, 2.0, 1.0, D), (3.2, 1.0, 1.5, D)]


def run(name, convection=None, **kw):
    case = ic.sphere_case(name, n, L, SPHERES, 0.01, 1.0, 0.2, 0.01,
                          patches=fc.channel_patches(), control="", **kw)
    if convection:
        ic.set_convection(case, convection)
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    t = fc.latest_time(case)
    return case, t


def main():
    chk = fc.Check("ibm operators")
    for viscous in ("crankNicolson", "explicit"):
        out = {}
        for ops in ("generic", "cartesian"):
            # linear: the generic path's fvSchemes Gauss linear
            case, t = run("ibmOperators-%s-%s" % (viscous, ops), viscous=viscous, operators=ops,
                          convection="linear" if ops == "cartesian" else None)
            out[ops] = (fc.read_internal(case, t, "U"),
                        ic.read_cloud_field(case, t, "hydroForce"))
        (Ug, Fg), (Uc, Fc) = out["generic"], out["cartesian"]
        um = max(abs(c) for u in Uc for c in u)
        fm = max(abs(c) for f in Fc for c in f)
        du = max(abs(a - b) for u, v in zip(Ug, Uc) for a, b in zip(u, v)) / um
        df = max(abs(a - b) for f, g in zip(Fg, Fc) for a, b in zip(f, g)) / fm
        chk.that(len(Ug) == len(Uc) == n[0] * n[1] * n[2] and len(Fg) == len(Fc) == 5
                 and du < 1e-10 and df < 1e-10,
                 "%s: generic = cartesian, |dU| %.2g, |dF| %.2g (relative)" % (viscous, du, df))

    off, t = run("ibmOperators-off", ibm=ic.ibm_dict(active="no"))
    plain, t2 = run("ibmOperators-none")
    os.remove(os.path.join(plain, "constant", "immersedBoundaryProperties"))
    fc.run(plain, ["foamListTimes", "-rm"], "rm")
    fc.run(plain, ["ibmDemFoam"], "ibmDemFoam")
    same = all(open(os.path.join(off, t, f), "rb").read() ==
               open(os.path.join(plain, t, f), "rb").read() for f in ("U", "p", "phi"))
    chk.that(t == t2 and same, "active no: U, p, phi at t = %s byte for byte those without "
             "the dictionary" % t)
    chk.that(not os.path.isdir(os.path.join(off, t, "lagrangian")), "active no: no cloud written")

    residuals = []
    for passes in (1, 2, 4):
        case, _ = run("ibmOperators-passes%d" % passes, ibm=ic.ibm_dict(nPasses=passes))
        r = fc.log_values(case, "ibmDemFoam", r"residual \|U_d - U\| max (\S+)")
        residuals.append(r[-1])
    print("  residual max after the last pass, 1 2 4 passes:", residuals)
    chk.that(residuals[0] > residuals[1] > residuals[2],
             "the residual falls with the passes: %s" % residuals)
    chk.that(residuals[1] < 0.05, "2 passes: residual %.3g below 5%% of U_b" % residuals[1])
    chk.done()


if __name__ == "__main__":
    main()
