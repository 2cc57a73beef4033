# SPDX-License-Identifier: GPL-3.0-or-later
"""The cartesian fluid step and the FFT solves do not depend on the order of
the cells.

Their loops and the moves between processor boxes and y-slabs run over runs
of cells consecutive both in cell order and in the grid (the x rows of a
blockMesh grid); any other order gives shorter runs and must give the same
result.  A perturbed 3D channel (operators cartesian, both viscous schemes)
is run on the blockMesh grid and on the same grid renumbered by
renumberMesh (Cuthill-McKee, which breaks the rows), serial and on 2 ranks
split in x: U and p, matched by cell centre, equal the blockMesh run's to
1e-10 relative (compares runs).
"""
import math
import os

from testlib import foamcase as fc

N, L = (16, 16, 8), (2.0, 2.0, 1.0)


def case(name, viscous, renumber, parts=None):
    kw = dict(nu=0.01, endTime=0.1, deltaT=0.01, viscous=viscous, p_tol=1e-14,
              p_solver="FFT", u_solver="PCG", operators="cartesian",
              U0=fc.perturbed_channel_flow(L[1], L[0], L[2]))
    if parts:
        kw["decomposition"] = ("simple", parts)
    c = fc.channel_case(name, N, L, **kw)
    if renumber:
        fc.run(c, ["renumberMesh", "-overwrite"], "renumberMesh")
    fc.run(c, ["postProcess", "-func", "writeCellCentres", "-time", "0"], "cellCentres")
    if parts:
        fc.run(c, ["decomposePar"], "decomposePar")
        fc.run(c, ["ibmDemFoam"], "ibmDemFoam", np=2)
        fc.run(c, ["reconstructPar", "-latestTime"], "reconstructPar")
    else:
        fc.run(c, ["ibmDemFoam"], "ibmDemFoam")
    return c


def by_cell(c):
    """U and p keyed by the (i, j, k) of each cell centre; the cell order."""
    h = [L[d] / N[d] for d in range(3)]
    ijk = [tuple(int(math.floor(x[d] / h[d])) for d in range(3))
           for x in fc.read_internal(c, "0", "C")]
    t = fc.latest_time(c)
    out = {f: dict(zip(ijk, fc.read_internal(c, t, f))) for f in ("U", "p")}
    return out, ijk


def rel_diff(a, b):
    def flat(v):
        return list(v) if isinstance(v, (list, tuple)) else [v]
    if set(a) != set(b):
        return math.inf
    scale = max(abs(x) for v in b.values() for x in flat(v))
    return max(abs(x - y) for k in b for x, y in zip(flat(a[k]), flat(b[k]))) / scale


def main():
    check = fc.Check("cellOrder")
    for viscous in ("crankNicolson", "explicit"):
        ref, ref_order = by_cell(case("cellOrder-ref-" + viscous, viscous, False))
        for parts in (None, (2, 1, 1)):
            label = "serial" if parts is None else "2 ranks split in x"
            run, order = by_cell(case("cellOrder-renumbered-%s-%s" % (
                viscous, "np1" if parts is None else "np2"), viscous, True, parts))
            moved = sum(a != b for a, b in zip(order, ref_order)) / len(order)
            d = max(rel_diff(run[f], ref[f]) for f in ("U", "p"))
            print("  %s, renumbered mesh, %s: %.0f%% of the cells moved; max relative "
                  "difference of U and p to the blockMesh order %.1e"
                  % (viscous, label, 100 * moved, d))
            check.that(moved > 0.5, "%s, %s: renumberMesh changed the cell order" % (
                viscous, label))
            check.that(d < 1e-10, "%s, %s: renumbered mesh equals the blockMesh order to "
                       "1e-10" % (viscous, label))
    check.done()


if __name__ == "__main__":
    main()
