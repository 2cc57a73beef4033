# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the grid tests: single-block meshes with an arbitrary origin,
decompositions (simple, hierarchical, manual) and the parsed output of
checkCartesianGrid.  Not a test itself (tests/run only runs test_*.py).
"""
import re

from testlib import foamcase as fc  # noqa: E402

def make_case(name, n, L, origin, patches, grading=(1, 1, 1)):
    """A case in tests/work/grid-<name> with its mesh built."""
    case = fc.new_case("grid-" + name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches, grading, origin))
    fc.write(case, "system/controlDict", fc.control_dict(1, 1, application="checkCartesianGrid"))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution())
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def block_cells(n):
    """(i, j, k) of every cell of a single-block mesh in blockMesh order (i fastest)."""
    return [(i, j, k) for k in range(n[2]) for j in range(n[1]) for i in range(n[0])]


def decompose(case, nprocs, method, n=None, assignment=None):
    """decomposePar with simple/hierarchical (n = pieces per direction) or
    manual (assignment = processor of each cell in blockMesh order).
    Returns decomposePar's own cell -> processor map (from -cellDist)."""
    if method == "manual":
        fc.write(case, "constant/cellDecomposition",
                 "%d\n(\n%s\n)\n" % (len(assignment), "\n".join(str(p) for p in assignment)),
                 cls="labelList")
        coeffs = 'coeffs { dataFile "cellDecomposition"; }'
    else:
        coeffs = "coeffs { n (%d %d %d); delta 0.001; order xyz; }" % tuple(n)
    fc.write(case, "system/decomposeParDict",
             "numberOfSubdomains %d;\nmethod %s;\n%s\n" % (nprocs, method, coeffs))
    fc.run(case, ["decomposePar", "-force", "-cellDist"], "decomposePar")
    return [int(round(p)) for p in fc.read_internal(case, "0", "cellDist")]


VEC = r"\(([^()]*)\)"


def _vec(text, key, conv=float):
    m = re.search(r"^\s*%s\s+%s" % (key, VEC), text, re.M)
    return tuple(conv(x) for x in m.group(1).split()) if m else None


def check_grid(case, nprocs=1, log="checkCartesianGrid"):
    """Run checkCartesianGrid (serial or in parallel); never raises on failure.
    Returns (proc, info) with info the parsed output (None entries when absent):
    origin, spacing, nCells, periodic, empty, boxes {proc: (start, size,
    neighbours as ((x0 x1) (y0 y1) (z0 z1)))}, mismatches, centreError."""
    proc = fc.run(case, ["checkCartesianGrid"], log, np=nprocs, check=False)
    out = proc.stdout
    info = {
        "origin": _vec(out, "origin"),
        "spacing": _vec(out, "spacing"),
        "nCells": _vec(out, "nCells", int),
        "periodic": _vec(out, "periodic", lambda s: bool(int(s))),
        "empty": _vec(out, "empty", lambda s: bool(int(s))),
        "boxes": {},
        "mismatches": None,
        "centreError": None,
    }
    pat = (r"^(?:\[(\d+)\] )?box start %s size %s neighbours((?: -?\d+){6})\s*$"
           % (VEC, VEC))
    for m in re.finditer(pat, out, re.M):
        p = int(m.group(1)) if m.group(1) is not None else 0
        nb = [int(x) for x in m.group(4).split()]
        info["boxes"][p] = (tuple(int(x) for x in m.group(2).split()),
                            tuple(int(x) for x in m.group(3).split()),
                            ((nb[0], nb[1]), (nb[2], nb[3]), (nb[4], nb[5])))
    m = re.search(r"^ijk round trip mismatches (\d+)", out, re.M)
    info["mismatches"] = int(m.group(1)) if m else None
    m = re.search(r"^max centre error (\S+)", out, re.M)
    info["centreError"] = float(m.group(1)) if m else None
    return proc, info
