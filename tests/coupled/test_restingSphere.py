#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A sphere at rest on the bottom wall in quiescent fluid (rho_p/rho_f 2.5,
Ga 10, D/dx 8, mode coupled): static equilibrium, the reference.  Its contact
with the wall must carry its whole buoyant weight W and the fluid nothing,
at the library's virtual mass 1 and at 3.  (The virtual-mass balance once
held the weight alone, without the contacts: the fluid then carried
C/(m_p + C) of W, 29% at 1 and 55% at 3, and every bed was that much
lighter.)  Also for three spheres stacked in a column, the middle one
carrying the top one: contacts between spheres, not only with the wall.
At rest the balance holds to round-off (measured: 1.7e-13 W, |u| 3.8e-14
u_g): TOL and U_REST.

Deliberately wrong input (the test must fail): --wrong overlap places
the spheres at the contact distance without the overlap that carries
their weight: they sink by D/17000 per weight and ring on their
contacts."""
import math
import os
import sys

from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402

RATIO, GA, RES = 2.5, 10.0, 8
TOL = 1e-11         # of W (with the weight alone in the balance: 0.29 W and 0.55 W)
U_REST = 1e-12      # u_g


def resting(vm, spheres):
    """Units D = 1, u_g = 1; the spheres on the wall and on each other."""
    nu, g = 1.0 / GA, 1.0 / (RATIO - 1)
    L = (4.0, 4.0, 4.0)
    n = tuple(int(L[i] * RES) for i in range(3))
    h = 1.0 / RES
    dt = 0.4 * h * h / (3 * nu)
    steps = 40 * int(math.ceil(3.0 / dt / 40))
    case = cc.sphere_box("test-restingSphere-vm%g-%d" % (vm, len(spheres)), n, L, spheres,
                         nu, RATIO, 1.0, (0, -g, 0), steps, dt, steps // 4,
                         patches=fc.channel_patches())
    fc.write(case, "constant/immersedBoundaryProperties",
             ic.ibm_dict(retraction=0.3) + "virtualMass %g;\n" % vm)
    cc.run(case)
    t = fc.latest_time(case)
    W = (RATIO - 1) * g * cc.sphere_volume(1.0)
    F = [f[1] / W for f in ic.read_cloud_field(case, t, "hydroForce")]
    C = [c[1] / W for c in ic.read_cloud_field(case, t, "contactForce")]
    U = max(math.sqrt(sum(c * c for c in u)) for u in ic.read_cloud_field(case, t, "U"))
    return case, F, C, U


def main():
    chk = fc.Check("resting sphere")
    # at their equilibrium: contacts act at gaps below Delta_c = dx, with an
    # overlap of (weight carried)/k_n = D/17000 per weight
    x, z, dc = 2.0, 2.0, 1.0 / RES
    overlap = 0.0 if sys.argv[1:] == ["--wrong", "overlap"] else 1 / 17000.0
    for vm in (1, 3):
        for N in (1, 3):
            y, spheres = 0.0, []
            for k in range(N):
                y += (0.5 if k == 0 else 1.0) + dc - (N - k) * overlap
                spheres.append((x, y, z, 1.0))
            case, F, C, U = resting(vm, spheres)
            print("  virtual mass %g, %d sphere(s): fluid force %s W, contact force - W %s W, "
                  "|u| max %.1e u_g" % (vm, len(spheres), " ".join("%+.1e" % f for f in F),
                                       " ".join("%+.1e" % (c - 1) for c in C), U))
            chk.that(not cc.blew_up(case), "no nan or inf in the log")
            chk.that(all(abs(f) < TOL for f in F),
                     "virtual mass %g, %d sphere(s): the fluid carries less than %g W"
                     % (vm, len(spheres), TOL))
            # the net contact force on each (from below less from above)
            chk.that(all(abs(c - 1.0) < TOL for c in C),
                     "virtual mass %g, %d sphere(s): the net contact force on each is its "
                     "weight within %g W" % (vm, len(spheres), TOL))
            chk.that(U < U_REST, "at rest (|u| < %g u_g)" % U_REST)
    chk.done()


if __name__ == "__main__":
    main()
