#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Galilean invariance of the forcing: a sphere translating at constant
velocity -U through fluid whose mean (over the whole box, sphere included) is
at rest feels the drag of the fixed sphere in the same box with mean flow U
(Re = U D/nu = 10, one sphere in a triply periodic cube of solid fraction
0.216, D/dx = 8.9, retraction 0.3, 0.6 viscous times L^2/nu: the moving
sphere crosses the box eight times).  The drags, from the markers' forces, agree within
1% (the issue's bound; the full runs at D/dx 8.9 and 13.4 give 0.05% and
0.14%); each equals the driving pressure gradient times the box volume
(averaged over the last fifth of the run for the moving sphere, whose drag
ripples as it crosses the cells) within 1%, and the fixed sphere's to
round-off (1e-12; measured 1.7e-15: the momentum balance of the flow-rate
controlled step)."""
import math
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402


def main():
    chk = fc.Check("galilean")
    phi, N, Re, D, Ub = 0.216, 12, 10.0, 1.0, 0.1
    L = D * (math.pi / 6 / phi) ** (1 / 3)
    h = L / N
    nu = Ub * D / Re
    dt = min(0.45 * h * h / (3 * nu), 0.3 * h / Ub)
    T = 0.6 * L * L / nu
    res = {}
    for name, ubar, motion in (
            ("fixed", Ub, "holdAll yes;"),
            ("moving", 0.0, "prescribedMotion { U (%r 0 0); omega (0 0 0); }" % -Ub)):
        case = ic.sphere_case("ibmGalilean-" + name, (N, N, N), (L, L, L),
                              [(L / 2, L / 2, L / 2, D)], nu, ubar, T, dt,
                              ibm=ic.ibm_dict(retraction=0.3), motion=motion, writeInterval=T)
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        t = fc.latest_time(case)
        F = ic.read_cloud_field(case, t, "hydroForce")[0][0]
        x = ic.read_cloud_field(case, t, "centre")[0][0]
        g = [float(l.split()[1]) for l in open(os.path.join(
            case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
        tail = g[-len(g) // 5:]
        res[name] = (F, sum(tail) / len(tail) * L ** 3, g[-1] * L ** 3, x)
        print("  %s: drag %.8g, driving gradient x volume %.8g (last %.8g), x_c %.4g"
              % ((name,) + res[name]))
    Ff, _, gf, _ = res["fixed"]
    Fm, gm, _, xm = res["moving"]
    chk.that(abs(xm - (L / 2 - Ub * T) % L) < 1e-9 * L,
             "the moving sphere moved with U: x_c = %.6g" % xm)
    ratio = Fm / max(abs(Ff), 1e-300)
    chk.that(abs(ratio - 1) < 0.01, "moving / fixed drag = %.5f (within 1%%)" % ratio)
    rel = abs(gf - Ff) / max(abs(Ff), 1e-300)
    chk.that(rel < 1e-12, "fixed: drag = driving gradient x volume (%.2g, bound 1e-12)" % rel)
    rel = abs(gm - Fm) / max(abs(Fm), 1e-300)
    chk.that(rel < 0.01, "moving: drag = mean driving gradient x volume (%.2g)" % rel)
    chk.done()


if __name__ == "__main__":
    main()
