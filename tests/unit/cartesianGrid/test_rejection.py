# SPDX-License-Identifier: GPL-3.0-or-later
"""cartesianGrid rejects what it cannot index, and accepts what it can.

On a 12x6x4 mesh (3x1x2 box at (-1.25, 0.5, 3), cyclic x and z, walls y):
- graded meshes (simpleGrading (1 2 1), and (1 1 3) as a control on the
  direction named) must stop checkCartesianGrid with a non-zero exit and a
  message saying the cell width in that direction is not uniform, with the
  extreme widths of the grading (first width h1 = L (r - 1)/(r^n - 1),
  r = g^(1/(n-1)), last width g h1) and the advice simpleGrading (1 1 1);
- manual decompositions into non-box pieces on 2 ranks (a checkerboard and
  an L-shaped piece, standing in for scotch/metis) must stop it with
  "not a box decomposition" and "simple or hierarchical", with the cell
  counts of the offending piece and of its bounding box;
- the same uniform mesh in serial, decomposed with simple (2 1 1), and a
  manual decomposition whose pieces are boxes must pass (exit 0, 0 round
  trip mismatches), so the rejections are about the grid, not the method.
"""
import re

from testlib import gridcase as gc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

N, L = (12, 6, 4), (3.0, 1.0, 2.0)
ORIGIN = (-1.25, 0.5, 3.0)
PATCHES = {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
           "ymin": ("bottom", "wall"), "ymax": ("top", "wall"),
           "zmin": ("zmin", "cyclic"), "zmax": ("zmax", "cyclic")}


def fatal(proc):
    """The text of the FatalError (from its banner on), without [proc] prefixes."""
    out = re.sub(r"^\[\d+\] ?", "", proc.stdout, flags=re.M)
    i = out.find("FOAM FATAL ERROR")
    return out[i:] if i >= 0 else ""


def passes(check, label, proc, info):
    check.that(proc.returncode == 0, "%s: accepted, exit 0 (got %d)" % (label, proc.returncode))
    check.that(info["mismatches"] == 0,
               "%s: ijk round trip mismatches %s == 0" % (label, info["mismatches"]))
    check.that("FOAM FATAL ERROR" not in proc.stdout, "%s: no FatalError" % label)


def rejects(check, label, proc, phrases, absent=()):
    msg = fatal(proc)
    check.that(proc.returncode != 0, "%s: rejected, exit %d != 0" % (label, proc.returncode))
    check.that(bool(msg), "%s: stopped by a FOAM FATAL ERROR" % label)
    for p in phrases:
        check.that(p in msg, "%s: message contains '%s'" % (label, p))
    for p in absent:
        check.that(p not in msg, "%s: message does not contain '%s'" % (label, p))
    first = [l.strip() for l in msg.splitlines() if l.strip()][:3]
    print("    message: %s" % " | ".join(first))
    return msg


def names_proc(check, label, msg, p):
    # Tolerates the quotes cartesianGrid.C currently prints, (processor "0)"
    m = re.search(r'\(processor "?(\d+)\)?"?\)?:', msg)
    got = int(m.group(1)) if m else None
    check.that(got == p, "%s: message blames processor %d (got %s)" % (label, p, got))
    if m and m.group(0) != "(processor %d):" % p:
        print("    note: processor printed as %s, not (processor %d):" % (m.group(0), p))


def graded_widths(n, Lg, g):
    """Smallest and largest cell of a blockMesh simpleGrading g over n cells."""
    r = g ** (1.0 / (n - 1))
    h1 = Lg * (r - 1) / (r ** n - 1)
    return min(h1, g * h1), max(h1, g * h1)


def main():
    check = fc.Check("rejection")

    # Uniform mesh: accepted in serial, with simple and with box-shaped manual pieces
    case = gc.make_case("reject-uniform", N, L, ORIGIN, PATCHES)
    print("uniform mesh, serial:")
    passes(check, "uniform serial", *gc.check_grid(case))
    print("uniform mesh, simple (2 1 1) on 2:")
    gc.decompose(case, 2, "simple", n=(2, 1, 1))
    passes(check, "uniform simple (2 1 1)", *gc.check_grid(case, 2, "checkCartesianGrid.simple"))

    cells = gc.block_cells(N)
    print("uniform mesh, manual box pieces (j < 3 | j >= 3) on 2:")
    boxes = [0 if j < 3 else 1 for (i, j, k) in cells]
    check.that(gc.decompose(case, 2, "manual", assignment=boxes) == boxes,
               "manual boxes: (premise) decomposePar used the assignment")
    passes(check, "uniform manual boxes", *gc.check_grid(case, 2, "checkCartesianGrid.boxes"))

    # Non-box pieces.  Checkerboard: each piece has 144 cells in a bounding
    # box of the whole domain (288).  L-shape: proc 0 = {i < 6} + {6 <= i < 9,
    # j < 3}: 144 + 36 = 180 cells in the box i 0..8 x j 0..5 x k 0..3 = 216.
    n_all = N[0] * N[1] * N[2]
    pieces = {
        "checkerboard": ([(i + j + k) % 2 for (i, j, k) in cells], n_all // 2, n_all),
        "L-shape": ([0 if i < 6 or (i < 9 and j < 3) else 1 for (i, j, k) in cells],
                    180, 9 * 6 * 4),
    }
    for name, (assign, nc, nbox) in pieces.items():
        label = "manual %s on 2" % name
        print("uniform mesh, %s:" % label)
        check.that(gc.decompose(case, 2, "manual", assignment=assign) == assign,
                   "%s: (premise) decomposePar used the assignment" % label)
        proc, _ = gc.check_grid(case, 2, "checkCartesianGrid." + name)
        msg = rejects(check, label, proc,
                      ["not a box decomposition", "simple or hierarchical",
                       "its %d cells do not fill their bounding box of %d cells" % (nc, nbox)])
        names_proc(check, label, msg, 0)

    # Only processor 1 of 3 is not a box: proc 0 = {i < 6}, proc 2 =
    # {i >= 9, j >= 3}, proc 1 = the L between them, 72 + 36 = 108 cells in
    # the box i 6..11 x j 0..5 x k 0..3 = 144.  The message must blame it.
    label = "manual L-shape on 3 (only processor 1 irregular)"
    print("uniform mesh, %s:" % label)
    assign = [0 if i < 6 else (2 if i >= 9 and j >= 3 else 1) for (i, j, k) in cells]
    check.that(gc.decompose(case, 3, "manual", assignment=assign) == assign,
               "%s: (premise) decomposePar used the assignment" % label)
    proc, _ = gc.check_grid(case, 3, "checkCartesianGrid.L3")
    msg = rejects(check, label, proc,
                  ["not a box decomposition", "simple or hierarchical",
                   "its 108 cells do not fill their bounding box of 144 cells"])
    names_proc(check, label, msg, 1)

    # Graded meshes: the direction named is the graded one
    for d, g in ((1, 2.0), (2, 3.0)):
        axis = "xyz"[d]
        grading = [1, 1, 1]
        grading[d] = g
        label = "simpleGrading (%g %g %g)" % tuple(grading)
        print("graded mesh, %s:" % label)
        case = gc.make_case("reject-graded-" + axis, N, L, ORIGIN, PATCHES, grading)
        proc, _ = gc.check_grid(case)
        others = ["cell width in %s" % a for a in "xyz" if a != axis]
        msg = rejects(check, label, proc,
                      ["not uniform", "cell width in %s is not uniform" % axis,
                       "simpleGrading (1 1 1)"], others)
        lo, hi = graded_widths(N[d], L[d], g)
        m = re.search(r"ranges from (\S+) to (\S+?)\.?\s", msg)
        got = (float(m.group(1)), float(m.group(2))) if m else None
        # The message prints 6 significant digits
        check.that(got is not None and abs(got[0] - lo) < 1e-5 * lo and abs(got[1] - hi) < 1e-5 * hi,
                   "%s: reported widths %s == graded extremes (%.8g, %.8g) to 6 digits"
                   % (label, got, lo, hi))

    check.done()


if __name__ == "__main__":
    main()
