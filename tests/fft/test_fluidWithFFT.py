"""The solver verification cases with the FFT solver, for the projections
and for the Crank-Nicolson momentum step: the same analytic references and
bounds as with PCG (test_poiseuille, test_taylorGreen), and the same
velocity as the PCG run of each case."""
import math
import os
import sys

here = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(here, "..", "lib"))
sys.path.insert(0, os.path.join(here, "..", "solver"))
import foamcase as fc
import test_poiseuille as pois
import test_taylorGreen as tg


def main():
    check = fc.Check("fluidWithFFT")
    for kind in ("closed", "open"):
        errs = [pois.solve(kind, m, p_solver="FFT", u_solver="FFT")[0] for m in (8, 16, 32)]
        order = fc.order(errs)
        print("  %s channel, FFT for p and U: L2 errors %s, orders %s" % (
            kind, ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
        check.that(errs[1] < 5e-3, "%s: L2 error < 0.5%% at 16 cells" % kind)
        check.that(all(1.8 <= q <= 2.2 for q in order), "%s: order within [1.8, 2.2]" % kind)
        for p_solver, u_solver in (("FFT", "PCG"), ("PCG", "PCG")):
            e = pois.solve(kind, 16, p_solver=p_solver, u_solver=u_solver)[0]
            check.that(abs(errs[1] - e) <= 1e-6 * e,
                       "%s: same error with p %s, U %s" % (kind, p_solver, u_solver))

    F = math.exp(-2 * tg.NU * tg.T)
    errs = []
    for N in (16, 32, 64):
        U, U0, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N, p_solver="FFT", u_solver="FFT")
        errs.append(fc.l2_relative(tg.flat(U), [F * c for c in tg.flat(U0)]))
        if N == 32:
            Up, _, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N)
            d = max(abs(a - b) for a, b in zip(tg.flat(U), tg.flat(Up)))
            check.that(d < 1e-9, "Taylor-Green N=32: FFT and PCG velocities agree (%.1e)" % d)
    order = fc.order(errs)
    print("  Taylor-Green, FFT for p and U: L2 errors %s, orders %s" % (
        ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
    check.that(all(1.8 <= q <= 2.2 for q in order), "Taylor-Green: spatial order within [1.8, 2.2]")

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
        check.that(d < 1e-8, "parallel FFT run %d%d%d equals serial PCG to 1e-8" % parts)
    check.done()


if __name__ == "__main__":
    main()
