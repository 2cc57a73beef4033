#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The delta kernels and the interpolation/spreading pair against exact values
(tests/unit/immersedBoundary/ibmKernelTest prints them):

- each kernel's discrete moments over 1000 positions: sum phi = 1, sum r phi = 0,
  sum phi^2 = 1/2 (roma3) and 3/8 (peskin4), peskin4's even and odd sums 1/2,
  all to 1e-14;
- spheres of two diameters away from walls and periodic seams (kernels whole):
  each carries Uhlmann's marker count round((pi/3)(12 (R/dx)^2 + 1)), a linear
  field is interpolated exactly and the spread forces carry exactly the
  markers' momentum (1e-13 relative);
- spheres across a processor boundary, a periodic seam and near a wall: the
  interpolation is the adjoint of spreading, <I u, F>_dV = <u, S F>_h^3, to
  1e-13 relative, serial and on 2 ranks (split in x, then in z), and every
  marker's interpolated velocity on 2 ranks equals the serial one to 1e-13.
"""
import glob
import math
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
n = (32, 24, 16)
h = 0.125
L = tuple(x * h for x in n)
D = 0.75


def values(out, key):
    return [l.split()[1:] for l in out.split("\n") if l.split()[:1] == [key]]


def markers(case):
    out = {}
    for path in glob.glob(os.path.join(case, "markers*.dat")) + glob.glob(
            os.path.join(case, "processor*", "markers*.dat")):
        with open(path) as f:
            for line in f:
                b, m, *u = line.split()
                out[(int(b), int(m))] = [float(x) for x in u]
    return out


def main():
    chk = fc.Check("kernels")
    fc.run(HERE, ["wmake", os.path.join(HERE, "ibmKernelTest")], "wmake-ibmKernelTest")

    interior = [(1.5, 1.5, 1.0, D), (2.6, 1.4, 1.0, 0.5)]
    case = ic.sphere_case("ibmKernels-interior", n, L, interior, 0.01, 1.0, 1, 0.01,
                          patches=fc.channel_patches(), control="")
    out = fc.run(case, ["ibmKernelTest"], "ibmKernelTest").stdout
    ref = {"roma3": 0.5, "peskin4": 0.375}
    for v in values(out, "kernel"):
        name, width = v[0], int(v[2])
        s0, s1, q0, q1, eo = (float(v[i]) for i in (4, 6, 8, 10, 12))
        chk.that(s0 < 1e-14 and s1 < 1e-14,
                 "%s (width %d): |sum phi - 1| = %.2g, |sum r phi| = %.2g" % (name, width, s0, s1))
        chk.that(abs(q0 - ref[name]) < 1e-14 and abs(q1 - ref[name]) < 1e-14,
                 "%s: sum phi^2 in [%.17g, %.17g], exact %g" % (name, q0, q1, ref[name]))
        if name == "peskin4":
            chk.that(eo < 1e-14, "peskin4: even and odd sums 1/2 to %.2g" % eo)
    chk.that(len(values(out, "kernel")) == 2, "both kernels reported")
    count = sum(round(math.pi / 3 * (12 * (d / 2 / h) ** 2 + 1)) for *_, d in interior)
    held = int(values(out, "markers")[0][0])
    chk.that(held == count, "two diameters: %d markers, Uhlmann's count %d" % (held, count))
    lin = float(values(out, "linear")[0][0])
    mom = float(values(out, "momentum")[0][0])
    chk.that(lin < 1e-13, "linear field interpolated exactly: relative error %.2g" % lin)
    chk.that(mom < 1e-13, "spread forces carry the markers' momentum: %.2g" % mom)

    boundary = [(2.0, 1.2, 1.0, D), (0.1, 1.5, 0.3, D), (3.0, D / 2 + 0.01, 1.0, D),
                (1.0, 2.0, 1.0, D), (1.0 + 1.1 * D, 2.0, 1.0, D)]
    serial = None
    for label, parts in (("serial", None), ("x", (2, 1, 1)), ("z", (1, 1, 2))):
        case = ic.sphere_case("ibmKernels-" + label, n, L, boundary, 0.01, 1.0, 1, 0.01,
                              patches=fc.channel_patches(), control="",
                              decomposition=("simple", parts) if parts else None)
        if parts:
            fc.run(case, ["decomposePar"], "decomposePar")
        out = fc.run(case, ["ibmKernelTest"], "ibmKernelTest", np=2 if parts else 1).stdout
        a, b = (float(x) for x in values(out, "adjoint")[0])
        rel = abs(a - b) / abs(a)
        chk.that(rel < 1e-13, "%s: <I u, F> = %.17g, <u, S F> = %.17g (relative %.2g)"
                 % (label, a, b, rel))
        m = markers(case)
        if serial is None:
            serial = m
            continue
        scale = max(abs(x) for u in serial.values() for x in u)
        same = set(m) == set(serial)
        diff = max(abs(x - y) for k in serial for x, y in zip(serial[k], m.get(k, [1e9] * 3)))
        chk.that(same and diff < 1e-13 * scale,
                 "%s: %d markers, interpolation equals serial to %.2g" % (label, len(m), diff / scale))
    chk.done()


if __name__ == "__main__":
    main()
