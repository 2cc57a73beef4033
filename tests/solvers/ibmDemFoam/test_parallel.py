# SPDX-License-Identifier: GPL-3.0-or-later
"""Serial and 2-rank parallel runs give the same velocity field (TOL relative).

A closed and an open channel start from a perturbed 3D field and run 20 steps
with tight Poisson and momentum tolerances, serial and decomposed with
simple in x, y (cutting across the wall-normal direction) and z; the
reconstructed velocity must match the serial one to TOL of its largest
component (measured: 1.4e-13 to 7.4e-13, the solvers' sums in another
order).

Deliberately wrong input (the test must fail): --wrong perturbation starts
the decomposed runs with the perturbation 3e-10 larger (relative) than the
serial run's.
"""
import sys

from testlib import foamcase as fc

n, L = (16, 16, 8), (2.0, 2.0, 1.0)
TOL = 1e-11


def final_U(case):
    return fc.read_internal(case, fc.latest_time(case), "U")


def main():
    check = fc.Check("parallel")
    wrong = sys.argv[1:] == ["--wrong", "perturbation"]
    for top in ("wall", "slip"):
        kw = dict(top=top, nu=0.01, endTime=0.2, deltaT=0.01, p_tol=1e-14,
                  U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))
        serial = fc.channel_case("parallel-%s-serial" % top, n, L, **kw)
        fc.run(serial, ["ibmDemFoam"], "ibmDemFoam")
        Us = final_U(serial)
        scale = max(max(abs(c) for c in v) for v in Us)
        for parts in ((2, 1, 1), (1, 2, 1), (1, 1, 2)):
            tag = "%d%d%d" % parts
            if wrong:
                kw["U0"] = fc.perturbed_channel_flow(L[1], L[0], L[2], amp=0.2 * (1 + 3e-10))
            case = fc.channel_case("parallel-%s-%s" % (top, tag), n, L,
                                   decomposition=("simple", parts), **kw)
            fc.run(case, ["decomposePar"], "decomposePar")
            proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=2)
            fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
            Up = final_U(case)
            diff = max(abs(a - b) for u, v in zip(Us, Up) for a, b in zip(u, v)) / scale
            print("  %s top, simple (%s): max relative difference %.2e, wall %.1f s"
                  % (top, " ".join(map(str, parts)), diff, proc.wall))
            check.that(len(Up) == len(Us) and diff < TOL,
                       "%s top, decomposition %s matches serial to %g" % (top, tag, TOL))
            check.that("Progress: t =" in proc.stdout, "%s top, %s: progress reported" % (top, tag))
    check.done()


if __name__ == "__main__":
    main()
