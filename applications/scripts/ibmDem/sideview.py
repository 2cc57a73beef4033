# SPDX-License-Identifier: GPL-3.0-or-later
"""The side view of a bed (plotBedAnalysis's particles.png): every sphere a
circle of its diameter in data units, the axes the box, at aspect 1.

    from ibmDem import sideview
    box = sideview.domain_box(case)          # ((xmin, ymin, zmin), (xmax, ymax, zmax)) or None
    sideview.draw(ax, centres, d, U, D, box)  # in units of D
"""
import os
import re


def domain_box(case):
    """The bounds of constant/polyMesh/points (ascii), or None."""
    path = os.path.join(case, "constant", "polyMesh", "points")
    try:
        with open(path, "rb") as fh:
            text = fh.read()
    except OSError:
        return None
    if b"binary" in text[:2000]:
        return None
    body = text.decode("ascii", "replace")
    nums = re.findall(r"\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)", body)
    if not nums:
        return None
    pts = [tuple(float(v) for v in p) for p in nums]
    return (tuple(min(p[k] for p in pts) for k in range(3)),
            tuple(max(p[k] for p in pts) for k in range(3)))


def draw(ax, centres, d, U, D, box=None, cmap="viridis"):
    """Circles of diameter d_i/D at (x_i, y_i)/D, coloured by u_x, drawn back
    to front in z; the axes span the box in x and y (or the particles' extent
    plus D) with equal scales.  Returns the EllipseCollection."""
    from matplotlib.collections import EllipseCollection
    if box is None:
        lo = [min(p[k] for p in centres) - D for k in range(3)]
        hi = [max(p[k] for p in centres) + D for k in range(3)]
        box = (lo, hi)
    order = sorted(range(len(centres)), key=lambda i: -centres[i][2])
    sizes = [d[i] / D for i in order]
    coll = EllipseCollection(sizes, sizes, [0.0] * len(order), units="xy",
                             offsets=[(centres[i][0] / D, centres[i][1] / D) for i in order],
                             offset_transform=ax.transData, cmap=cmap, edgecolors="none")
    coll.set_array([U[i][0] for i in order])
    ax.add_collection(coll)
    ax.set_xlim(box[0][0] / D, box[1][0] / D)
    ax.set_ylim(box[0][1] / D, box[1][1] / D)
    ax.set_aspect("equal")
    return coll
