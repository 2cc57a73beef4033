# SPDX-License-Identifier: GPL-3.0-or-later
"""The solver verification cases with the FFT solver, for the projections
and for the Crank-Nicolson momentum step: the bounds of test_poiseuille and
test_taylorGreen against their analytic references (Poiseuille: L2 error
< 0.5% and driving gradient within 0.5% at 16 cells, orders in [1.8, 2.2];
Taylor-Green, Crank-Nicolson: spatial orders in [1.8, 2.2], temporal orders
>= 1.9), and the same velocity field as the PCG run (Poiseuille at 16 cells
with FFT for p only and with PCG for both; Taylor-Green at 32^2), to 1e-10
of the largest velocity.  A perturbed 3D channel on 2 ranks with FFT for p
and U equals the serial PCG run to 1e-10."""
import math
import os

from testlib import foamcase as fc
from unit.fluid import test_poiseuille as pois
from unit.fluid import test_taylorGreen as tg


def max_difference(a, b):
    """Largest |a - b| over the values, relative to the largest |b|; inf when
    the lengths differ."""
    if len(a) != len(b):
        return math.inf
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(y) for y in b)


def main():
    check = fc.Check("fluidWithFFT")
    for kind in ("closed", "open"):
        runs = [pois.solve(kind, m, p_solver="FFT", u_solver="FFT") for m in (8, 16, 32)]
        errs = [r[0] for r in runs]
        order = fc.order(errs)
        gerr = pois.gradient_error(runs[1][1])
        print("  %s channel, FFT for p and U: L2 errors %s, orders %s, gradP error %.2e at 16"
              " cells" % (kind, ["%.3e" % e for e in errs], ["%.2f" % q for q in order], gerr))
        check.that(errs[1] < 5e-3, "%s: L2 error < 0.5%% at 16 cells" % kind)
        check.that(gerr < 5e-3, "%s: driving gradient within 0.5%% of 3 nu Ub/H^2" % kind)
        check.that(all(1.8 <= q <= 2.2 for q in order), "%s: order within [1.8, 2.2]" % kind)
        u = runs[1][3]
        for p_solver, u_solver in (("FFT", "PCG"), ("PCG", "PCG")):
            other = pois.solve(kind, 16, p_solver=p_solver, u_solver=u_solver)[3]
            d = max_difference(u, other)
            print("  %s channel, 16 cells: velocity with p %s, U %s against FFT for both:"
                  " %.1e of max |u|" % (kind, p_solver, u_solver, d))
            check.that(d < 1e-10, "%s: same velocity field with p %s, U %s (to 1e-10)"
                       % (kind, p_solver, u_solver))

    F = math.exp(-2 * tg.NU * tg.T)
    errs = []
    for N in (16, 32, 64):
        U, U0, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N, p_solver="FFT", u_solver="FFT")
        errs.append(fc.l2_relative(tg.flat(U), [F * c for c in tg.flat(U0)]))
        if N == 32:
            Up, _, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N)
            d = max_difference(tg.flat(U), tg.flat(Up))
            check.that(d < 1e-10, "Taylor-Green N=32: FFT and PCG velocities agree to 1e-10 (%.1e of"
                       " max |u|)" % d)
    order = fc.order(errs)
    print("  Taylor-Green, FFT for p and U: L2 errors %s, orders %s" % (
        ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
    check.that(all(1.8 <= q <= 2.2 for q in order), "Taylor-Green: spatial order within [1.8, 2.2]")
    q = tg.temporal_orders("crankNicolson", p_solver="FFT", u_solver="FFT")
    check.that(all(x >= 1.9 for x in q), "Taylor-Green: temporal orders %s at least 1.9"
               % ["%.2f" % x for x in q])

    # A perturbed 3D channel on 2 ranks with FFT for p and U against the
    # serial PCG run
    n, L = (16, 16, 8), (2.0, 2.0, 1.0)
    kw = dict(nu=0.01, endTime=0.2, deltaT=0.01, p_tol=1e-14,
              U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))
    serial = fc.channel_case("fluidFFT-serialPCG", n, L, **kw)
    fc.run(serial, ["ibmDemFoam"], "ibmDemFoam")
    for parts in ((2, 1, 1), (1, 2, 1)):
        case = fc.channel_case("fluidFFT-parallel-%d%d%d" % parts, n, L,
                               decomposition=("simple", parts), **kw)
        fc.write(case, "system/fvSolution", fc.fv_solution(p_tol=1e-14, p_solver="FFT", u_solver="FFT"))
        fc.run(case, ["decomposePar"], "decomposePar")
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=2)
        fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
        Us = fc.read_internal(serial, fc.latest_time(serial), "U")
        Up = fc.read_internal(case, fc.latest_time(case), "U")
        scale = max(max(abs(c) for c in v) for v in Us)
        d = max(abs(a - b) for u, v in zip(Us, Up) for a, b in zip(u, v)) / scale
        print("  2 ranks (%d %d %d), FFT for p and U, against serial PCG: %.1e" % (parts + (d,)))
        check.that(len(Up) == len(Us) and d < 1e-10,
                   "parallel FFT run %d%d%d equals serial PCG to 1e-10" % parts)
    check.done()


if __name__ == "__main__":
    main()
