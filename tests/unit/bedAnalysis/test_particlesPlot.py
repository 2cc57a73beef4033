# SPDX-License-Identifier: GPL-3.0-or-later
"""plotBedAnalysis's particles.png (ibmDem.sideview): each sphere is drawn as
a circle of diameter d in data units (checked on the rendered pixels: the
disc's area gives its radius, which must be d/2 within 2%), the axes span the
box in x and y, and the scales of x and y are equal (aspect 1); domain_box
reads the box from constant/polyMesh/points."""
import math
import os
import subprocess
import sys
import tempfile

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    # the scripts run with Debian's python3 (their shebang), which has matplotlib
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != \
            os.path.realpath("/usr/bin/python3") and not os.environ.get("IBMDEM_REEXEC"):
        sys.exit(subprocess.call(["/usr/bin/python3"] + sys.argv,
                                 env=dict(os.environ, IBMDEM_REEXEC="1")))
    print("SKIP: no matplotlib (apt-get install python3-matplotlib)")
    sys.exit(0)

from ibmDem import sideview  # noqa: E402

D = 2.0
BOX = ((0.0, 0.0, 0.0), (16.0, 8.0, 4.0))        # 8 D x 4 D x 2 D


def scale_px(ax):
    """Pixels per data unit along x and y."""
    o = ax.transData.transform((0, 0))
    return ax.transData.transform((1, 0))[0] - o[0], ax.transData.transform((0, 1))[1] - o[1]


def disc_radius_px(d):
    """Render one black sphere of diameter d on white; its radius in pixels
    from the area of the dark pixels."""
    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    coll = sideview.draw(ax, [(8.0, 4.0, 1.0)], [d], [(0, 0, 0)], D, BOX)
    coll.set_array(None)
    coll.set_facecolor("black")
    ax.set_axis_off()
    fig.canvas.draw()
    w, h = fig.canvas.get_width_height()
    rgba = bytes(fig.canvas.buffer_rgba())
    dark = sum(1 for i in range(0, len(rgba), 4) if rgba[i] < 128)
    sx, sy = scale_px(ax)
    plt.close(fig)
    return math.sqrt(dark / math.pi), sx, sy


def main():
    ok = True

    def check(cond, what):
        nonlocal ok
        print(("ok:   " if cond else "FAIL: ") + what)
        ok = ok and cond

    # a bed of spheres of two sizes
    centres = [(1.0 + 2.0 * i, 1.0 + (i % 2) * 1.5, 0.5 * i) for i in range(8)]
    d = [D if i % 3 else 0.5 * D for i in range(8)]
    fig, ax = plt.subplots(figsize=(10, 5))
    coll = sideview.draw(ax, centres, d, [(float(i), 0, 0) for i in range(8)], D, BOX)
    fig.canvas.draw()
    check(ax.get_xlim() == (0.0, 8.0) and ax.get_ylim() == (0.0, 4.0),
          "axes span the box in units of D: x %s, y %s" % (ax.get_xlim(), ax.get_ylim()))
    sx, sy = scale_px(ax)
    check(abs(sx / sy - 1) < 1e-9, "equal scales in x and y (%.4g, %.4g px per D)" % (sx, sy))
    check(len(coll.get_offsets()) == 8, "one circle per sphere")
    plt.close(fig)

    for dd in (D, 0.5 * D):
        r, sx, sy = disc_radius_px(dd)
        want = 0.5 * dd / D * sx
        check(abs(r / want - 1) < 0.02,
              "sphere of d = %g D drawn with radius %.2f px, d/2 = %.2f px" % (dd / D, r, want))

    with tempfile.TemporaryDirectory() as case:
        os.makedirs(os.path.join(case, "constant", "polyMesh"))
        with open(os.path.join(case, "constant", "polyMesh", "points"), "w") as fh:
            fh.write("FoamFile\n{\n    format ascii;\n    class vectorField;\n}\n\n4\n(\n"
                     "(0 0 0)\n(16 0 0)\n(0 8 4)\n(16 8 4)\n)\n")
        box = sideview.domain_box(case)
        check(box == ((0.0, 0.0, 0.0), (16.0, 8.0, 4.0)), "domain_box reads the mesh: %s" % (box,))
        check(sideview.domain_box(os.path.join(case, "none")) is None, "no mesh: None")

    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
