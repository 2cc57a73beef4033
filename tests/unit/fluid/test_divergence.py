# SPDX-License-Identifier: GPL-3.0-or-later
"""Divergence of the face flux after every projection, at the solver tolerance.

A closed channel starts from a smooth 3D field that is not divergence-free,
so every stage's projection has real work to do.  The solver logs
max|div(phi)|*deltaT before and after each projection; each projection must
reduce its own divergence by at least the factor the Poisson tolerance asks
for (the solver's residual is normalised by the size of that solve's
problem; a margin of 100 covers the max norm against that L1 norm), and a
looser tolerance must leave more of it (which shows that the figure
measures the projection).
"""

from testlib import foamcase as fc

PATTERN_BEFORE = r"max\|div\(phi\)\|\*deltaT before (\S+)"
PATTERN_AFTER = r"max\|div\(phi\)\|\*deltaT before \S+ after (\S+)"


def run(tol, viscous):
    n, L = (16, 16, 8), (2.0, 2.0, 1.0)
    case = fc.channel_case("divergence-%s-%g" % (viscous, tol), n, L, nu=0.01,
                           endTime=0.1, deltaT=0.01, viscous=viscous, p_tol=tol,
                           U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    before = fc.log_values(case, "ibmDemFoam", PATTERN_BEFORE)
    after = fc.log_values(case, "ibmDemFoam", PATTERN_AFTER)
    return before, after


def main():
    check = fc.Check("divergence")
    for viscous in ("crankNicolson", "explicit"):
        results = {}
        for tol in (1e-6, 1e-9):
            before, after = run(tol, viscous)
            results[tol] = after
            ratios = [a / b for a, b in zip(after, before)]
            worst = max(range(len(ratios)), key=lambda i: ratios[i])
            print("  %s tol %g: %d projections, max|div|*dt before %.2e..%.2e, "
                  "after at most %.2e; largest after/before %.2e (projection %d)"
                  % (viscous, tol, len(after), min(before), max(before), max(after),
                     ratios[worst], worst + 1))
            check.that(len(after) == 30 and len(before) == 30,
                       "%s: 30 projections logged (10 steps x 3 stages)" % viscous)
            check.that(min(before) > 1e-8, "%s: the flux before projection is far from divergence-free" % viscous)
            check.that(ratios[worst] < 100 * tol,
                       "%s tol %g: each projection reduces its own divergence by the tolerance"
                       " (worst %.1e)" % (viscous, tol, ratios[worst]))
        check.that(max(results[1e-6]) > 100 * max(results[1e-9]),
                   "%s: looser tolerance leaves more divergence" % viscous)
    check.done()


if __name__ == "__main__":
    main()
