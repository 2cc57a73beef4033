#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The RK3 convection of the cartesian path against its analytic discrete
solution: a transverse wave v = eps sin(k x) carried by a uniform stream
u = U along x in a triply periodic box obeys dv/dt + U dv/dx = nu lap(v)
with no pressure (the field is divergence-free and its convective term has
no gradient part).  A central face interpolation turns k into the modified
wavenumber k' of its face values,
  linear       k' dx = sin(t)
  cubic        k' dx = 5/4 sin(t) - 1/8 sin(2 t)
  fourthOrder  k' dx = 4/3 sin(t) - 1/6 sin(2 t)      (t = k dx),
the second-order Laplacian k^2 into (2 - 2 cos t)/dx^2, and the three-stage
Runge-Kutta step multiplies each mode by 1 + z + z^2/2 + z^3/6 with
z = -dt (i U k' + nu k2).  So after N steps the cell values are
eps Im(G^N exp(i k x)) to round-off, for each scheme, and the error against
the exact eps exp(-nu k^2 t) sin(k (x - U t)) falls with the scheme's
order: 16 and 32 cells per wavelength give 4 for linear and cubic, 16 for
fourthOrder.

Checks: each run equals its discrete solution to 1e-11 eps (a face weight
off by 1e-3 moves it by 1e-2), fourthOrder on 2 ranks split in x too (the
exchange of the central differences), and the observed order of the error
against the exact solution is 2 (linear, cubic) and 4 (fourthOrder) within
0.1.
"""
import cmath
import math

from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402

EPS, U, NU, CO, T = 1e-3, 1.0, 1e-4, 0.05, 1.0
KPRIME = {"linear": lambda t: math.sin(t),
          "cubic": lambda t: 1.25 * math.sin(t) - 0.125 * math.sin(2 * t),
          "fourthOrder": lambda t: 4.0 / 3.0 * math.sin(t) - math.sin(2 * t) / 6.0}
ORDER = {"linear": 2, "cubic": 2, "fourthOrder": 4}


def run(convection, n, ranks=1):
    """The wave of one wavelength over n cells: (cell x, v) at time T."""
    L = (1.0, 4.0 / n, 4.0 / n)
    cells = (n, 4, 4)
    dx = L[0] / n
    steps = int(round(T / (CO * dx / U)))
    dt = T / steps
    patches = ic.periodic_patches()
    case = fc.new_case("convectionOrder-%s-%d-np%d" % (convection, n, ranks))
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(cells, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(T, dt, T, "adjustTimeStep no;"))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution("explicit", 1e-12, "FFT", "FFT",
                                                       "cartesian", convection))
    fc.constant_dicts(case, NU, ("gradP", (0, 0, 0)))
    k = 2 * math.pi / L[0]
    centres = fc.cell_centres(cells, L)
    fc.write_fields(case, patches, U=fc.vector_list(
        [(U, EPS * math.sin(k * x), 0.0) for x, _, _ in centres]))
    fc.run(case, ["blockMesh"], "blockMesh")
    if ranks > 1:
        fc.write(case, "system/decomposeParDict",
                 "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d 1 1); }\n"
                 % (ranks, ranks))
        fc.run(case, ["decomposePar"], "decomposePar")
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=ranks)
        fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
    else:
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    Uend = fc.read_internal(case, fc.latest_time(case), "U")
    return [c[0] for c in centres], [u[1] for u in Uend], steps, dt, dx, k


def main():
    chk = fc.Check("convection order")
    for scheme, ranks in (("linear", 1), ("cubic", 1), ("fourthOrder", 1), ("fourthOrder", 2)):
        errors = []
        for n in (16, 32):
            x, v, steps, dt, dx, k = run(scheme, n, ranks)
            t = k * dx
            z = -dt * (1j * U * KPRIME[scheme](t) / dx + NU * (2 - 2 * math.cos(t)) / dx ** 2)
            G = (1 + z + z * z / 2 + z ** 3 / 6) ** steps
            discrete = max(abs(vi - EPS * (G * cmath.exp(1j * k * xi)).imag)
                           for xi, vi in zip(x, v)) / EPS
            exact = max(abs(vi - EPS * math.exp(-NU * k * k * T) * math.sin(k * (xi - U * T)))
                        for xi, vi in zip(x, v)) / EPS
            errors.append(exact)
            what = "%s%s, %d cells" % (scheme, ", %d ranks" % ranks if ranks > 1 else "", n)
            print("  %s per wavelength, %d steps: against its discrete solution %.2e, against "
                  "the exact one %.4e" % (what, steps, discrete, exact))
            chk.that(discrete < 1e-11, "%s: the discrete solution to 1e-11 (%.2e)"
                     % (what, discrete))
        order = math.log(errors[0] / errors[1]) / math.log(2)
        chk.that(abs(order - ORDER[scheme]) < 0.1, "%s on %d rank(s): observed order %.3f, "
                 "within 0.1 of %d" % (scheme, ranks, order, ORDER[scheme]))
    chk.done()


if __name__ == "__main__":
    main()
