"""The solver verification cases with the FFT Poisson solver: the same
analytic references and bounds as with PCG (test_poiseuille,
test_taylorGreen), and the same velocity as the PCG run of each case."""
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
        errs = [pois.solve(kind, m, p_solver="FFT")[0] for m in (8, 16, 32)]
        order = fc.order(errs)
        print("  %s channel with FFT: L2 errors %s, orders %s" % (
            kind, ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
        check.that(errs[1] < 5e-3, "%s: L2 error < 0.5%% at 16 cells" % kind)
        check.that(all(1.8 <= q <= 2.2 for q in order), "%s: order within [1.8, 2.2]" % kind)
        errPCG = pois.solve(kind, 16, p_solver="PCG")[0]
        check.that(abs(errs[1] - errPCG) <= 1e-6 * errPCG, "%s: same error as with PCG" % kind)

    F = math.exp(-2 * tg.NU * tg.T)
    errs = []
    for N in (16, 32, 64):
        U, U0, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N, p_solver="FFT")
        errs.append(fc.l2_relative(tg.flat(U), [F * c for c in tg.flat(U0)]))
        if N == 32:
            Up, _, _ = tg.solve(N, 0.005, "crankNicolson", "N%d" % N, p_solver="PCG")
            d = max(abs(a - b) for a, b in zip(tg.flat(U), tg.flat(Up)))
            check.that(d < 1e-9, "Taylor-Green N=32: FFT and PCG velocities agree (%.1e)" % d)
    order = fc.order(errs)
    print("  Taylor-Green with FFT: L2 errors %s, orders %s" % (
        ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
    check.that(all(1.8 <= q <= 2.2 for q in order), "Taylor-Green: spatial order within [1.8, 2.2]")
    check.done()


if __name__ == "__main__":
    main()
