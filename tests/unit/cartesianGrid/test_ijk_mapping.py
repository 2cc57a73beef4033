# SPDX-License-Identifier: GPL-3.0-or-later
"""cartesianGrid indexing of uniform meshes, serial and decomposed.

A 12x6x4 mesh of non-cubic cells (0.25 x 1/6 x 0.5) on a 3x1x2 box whose
lower corner is at (-1.25, 0.5, 3), periodic (cyclic) in x and z, walls in
y.  Expected values follow from the blockMesh parameters alone: origin =
lower corner, spacing = L/n, nCells = n, and for a decomposition into
(px py pz) equal pieces processor ix + px*(iy + py*iz) (decomposePar's
numbering, cross-checked against decomposePar -cellDist) owns the box
start (ix, iy, iz)*n/p, size n/p; its neighbour below/above in direction d is
the processor one piece down/up, wrapping round periodic directions (itself
when p_d = 1), and -1 at walls.  Also: a 2D mesh (one cell across empty z
patches), and a manual box decomposition whose faces meet two processors
or one whose box is not aligned (-2, severalNeighbours).  checkCartesianGrid must report 0 round-trip
mismatches and a centre error below 1e-8 cell widths in every case.
"""

from testlib import gridcase as gc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

N3, L3 = (12, 6, 4), (3.0, 1.0, 2.0)
N2, L2 = (12, 6, 1), (3.0, 1.0, 0.1)
ORIGIN = (-1.25, 0.5, 3.0)

PATCHES3 = {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
            "ymin": ("bottom", "wall"), "ymax": ("top", "wall"),
            "zmin": ("zmin", "cyclic"), "zmax": ("zmax", "cyclic")}
PATCHES2 = dict(PATCHES3, zmin=("front", "empty"), zmax=("back", "empty"))

PERIODIC3, EMPTY3 = (True, False, True), (False, False, False)
PERIODIC2, EMPTY2 = (True, False, False), (False, False, True)


def expected_layout(N, pieces, periodic, empty):
    """{proc: (start, size, neighbours)} and each cell's processor."""
    assert all(N[d] % pieces[d] == 0 for d in range(3))
    size = tuple(N[d] // pieces[d] for d in range(3))

    def procno(idx):
        return idx[0] + pieces[0] * (idx[1] + pieces[1] * idx[2])

    layout = {}
    for iz in range(pieces[2]):
        for iy in range(pieces[1]):
            for ix in range(pieces[0]):
                idx = (ix, iy, iz)
                nbrs = []
                for d in range(3):
                    pair = []
                    for step in (-1, 1):
                        m = idx[d] + step
                        if empty[d] or (not periodic[d] and not 0 <= m < pieces[d]):
                            pair.append(-1)
                            continue
                        other = list(idx)
                        other[d] = m % pieces[d]
                        pair.append(procno(other))
                    nbrs.append(tuple(pair))
                layout[procno(idx)] = (tuple(idx[d] * size[d] for d in range(3)),
                                       size, tuple(nbrs))
    cells = [procno((i // size[0], j // size[1], k // size[2]))
             for (i, j, k) in gc.block_cells(N)]
    return layout, cells


def check_summary(check, label, proc, info, N, L, periodic, empty):
    h = [L[d] / N[d] for d in range(3)]
    check.that(proc.returncode == 0, "%s: checkCartesianGrid exits 0 (got %d)"
               % (label, proc.returncode))
    o = info["origin"]
    check.that(o is not None and all(abs(o[d] - ORIGIN[d]) < 1e-9 for d in range(3)),
               "%s: origin %s == lower block corner %s" % (label, o, ORIGIN))
    s = info["spacing"]
    check.that(s is not None and all(abs(s[d] - h[d]) < 1e-9 * h[d] for d in range(3)),
               "%s: spacing %s == L/n = (%.12g %.12g %.12g)" % ((label, s) + tuple(h)))
    check.that(info["nCells"] == tuple(N), "%s: nCells %s == %s" % (label, info["nCells"], N))
    check.that(info["periodic"] == tuple(periodic),
               "%s: periodic flags %s == %s (cyclic patches)" % (label, info["periodic"], periodic))
    check.that(info["empty"] == tuple(empty),
               "%s: empty flags %s == %s (empty patches)" % (label, info["empty"], empty))
    check.that(info["mismatches"] == 0,
               "%s: ijk <-> cell round trip mismatches %s == 0" % (label, info["mismatches"]))
    e = info["centreError"]
    check.that(e is not None and e < 1e-8,
               "%s: max centre error %s < 1e-8 cell widths" % (label, e))


def check_boxes(check, label, info, layout):
    boxes = info["boxes"]
    check.that(sorted(boxes) == sorted(layout),
               "%s: one box line per processor %s" % (label, sorted(layout)))
    for p in sorted(layout):
        start, size, nbrs = layout[p]
        got = boxes.get(p)
        check.that(got is not None and got[:2] == (start, size),
                   "%s: processor %d box start %s size %s (got %s)"
                   % (label, p, start, size, got[:2] if got else None))
        for d in range(3):
            g = got[2][d] if got else None
            check.that(g == nbrs[d], "%s: processor %d neighbours in %s (below, above) %s (got %s)"
                       % (label, p, "xyz"[d], nbrs[d], g))


def decomposed(check, case, label, N, method, pieces, periodic, empty):
    nprocs = pieces[0] * pieces[1] * pieces[2]
    layout, cells = expected_layout(N, pieces, periodic, empty)
    dist = gc.decompose(case, nprocs, method, n=pieces)
    check.that(dist == cells, "%s: (premise) decomposePar -cellDist puts cell (i,j,k) on "
               "processor ix + px*(iy + py*iz)" % label)
    proc, info = gc.check_grid(case, nprocs, "checkCartesianGrid." + label)
    check_summary(check, label, proc, info, N, L3 if N == N3 else L2, periodic, empty)
    check_boxes(check, label, info, layout)


def main():
    check = fc.Check("ijk_mapping")

    # 3D, serial
    case = gc.make_case("ijk-3d", N3, L3, ORIGIN, PATCHES3)
    proc, info = gc.check_grid(case)
    print("3D serial (%s cells, origin %s):" % (N3, ORIGIN))
    check_summary(check, "3D serial", proc, info, N3, L3, PERIODIC3, EMPTY3)
    layout, _ = expected_layout(N3, (1, 1, 1), PERIODIC3, EMPTY3)
    check_boxes(check, "3D serial", info, layout)

    # 3D, decomposed
    for method, pieces in (("simple", (2, 1, 1)), ("simple", (1, 2, 1)),
                           ("hierarchical", (2, 1, 2)), ("simple", (4, 1, 1)),
                           ("hierarchical", (2, 2, 1))):
        nprocs = pieces[0] * pieces[1] * pieces[2]
        label = "3D %s (%d %d %d) on %d" % ((method,) + pieces + (nprocs,))
        print(label + ":")
        decomposed(check, case, label, N3, method, pieces, PERIODIC3, EMPTY3)

    # 3D, manual box decomposition with a face shared by two processors:
    # proc 0 owns i < 6; proc 1 i >= 6, j < 2; proc 2 i >= 6, j >= 2
    label = "3D manual boxes on 3"
    print(label + ":")
    assign = [0 if i < 6 else (1 if j < 2 else 2) for (i, j, k) in gc.block_cells(N3)]
    dist = gc.decompose(case, 3, "manual", assignment=assign)
    check.that(dist == assign, "%s: (premise) decomposePar used the manual assignment" % label)
    proc, info = gc.check_grid(case, 3, "checkCartesianGrid.manual")
    check_summary(check, label, proc, info, N3, L3, PERIODIC3, EMPTY3)
    # Processors 1 and 2 meet only processor 0 across x (both faces: x is
    # periodic), but its box is not aligned with theirs: severalNeighbours
    # (-2, cartesianGrid.H: a face not shared with exactly one box of the
    # same extent), as processor 0's x faces, which meet both
    layout = {0: ((0, 0, 0), (6, 6, 4), ((-2, -2), (-1, -1), (0, 0))),
              1: ((6, 0, 0), (6, 2, 4), ((-2, -2), (-1, 2), (1, 1))),
              2: ((6, 2, 0), (6, 4, 4), ((-2, -2), (1, -1), (2, 2)))}
    check_boxes(check, label, info, layout)

    # 2D: one cell across empty z patches
    case = gc.make_case("ijk-2d", N2, L2, ORIGIN, PATCHES2)
    proc, info = gc.check_grid(case)
    print("2D serial (%s cells, empty z):" % (N2,))
    check_summary(check, "2D serial", proc, info, N2, L2, PERIODIC2, EMPTY2)
    layout, _ = expected_layout(N2, (1, 1, 1), PERIODIC2, EMPTY2)
    check_boxes(check, "2D serial", info, layout)
    for method, pieces in (("simple", (2, 1, 1)), ("hierarchical", (2, 2, 1))):
        nprocs = pieces[0] * pieces[1] * pieces[2]
        label = "2D %s (%d %d %d) on %d" % ((method,) + pieces + (nprocs,))
        print(label + ":")
        decomposed(check, case, label, N2, method, pieces, PERIODIC2, EMPTY2)

    check.done()


if __name__ == "__main__":
    main()
