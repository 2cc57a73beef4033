# SPDX-License-Identifier: GPL-3.0-or-later
"""A synthetic bed of known wavelength, amplitude and celerity.

Stacks of spheres (D = 1, D/dx = 4, 1.01 D apart) whose top spheres lie on
y = H0 + A sin(2 pi (x - c t)/lambda), in four spanwise rows staggered by
D/4, written as the particle states at t = 0 and t = 1; postProcess runs
bedInterface and particleFlux over them.  The rms amplitude must be
A/sqrt(2), lambda_av = lambda and the celerity c, each within 3%; max - min
of h_b within 5% of 2A.  The same on 2 ranks (split in x and in z) and on 4 (split in y) gives
the same series to 1e-10.
"""
import math

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

D, H0, A, C = 1.0, 5.0, 2.0, 1.3
L = (50.5, 10.0, 4.0)
N = (202, 40, 16)
LAMBDA = L[0] / 2      # its half is 50.5 cells: between grid points
COLUMNS = 50           # 1.01 D apart
FUNCS = {"bed": ("bedInterface", ["celerityLag 1;", "writeFields no;"]),
         "flux": ("particleFlux", [])}
FILES = [("bed", "bedHeight"), ("bed", "bedProfile"), ("bed", "correlation"),
         ("bed", "celerity"), ("flux", "flux"), ("flux", "fluxProfile")]


def bed(t):
    parts = []
    for k in range(4):
        for m in range(COLUMNS):
            x = (m + 0.5 + k / 4) * L[0] / COLUMNS
            y = H0 + A * math.sin(2 * math.pi * (x - C * t) / LAMBDA)
            while y > D / 2:
                parts.append(dict(x=(x % L[0], y, (k + 0.5) * D), d=D,
                                  U=(0.01 * y, 0, 0)))
                y -= D
    return parts


def make(name, decompose=None):
    c = bc.case(name, N, L, FUNCS, decompose=decompose)
    if decompose:
        fc.run(c, ["decomposePar", "-force"], "decomposePar")
    for t in ("0", "1"):
        if decompose:
            bc.write_decomposed_state(c, bed(float(t)), L, decompose, time=t)
        else:
            bc.write_state(c, bed(float(t)), N, L, time=t)
    return c


def main():
    check = fc.Check("synthetic")
    c = make("synthetic")
    bc.post_process(c)
    rows, header = bc.series(c, "bed", "bedHeight")
    check.that(header.split()[1:] == ["time", "mean", "min", "max", "rms", "lambda_av"],
               "bedHeight.dat has its header line")
    check.that([r[0] for r in rows] == [0.0, 1.0], "one row per written time")
    for t, mean, lo, hi, rms, lam in rows:
        print("  t %g: <h_b> %.4f min %.4f max %.4f rms %.4f (A/sqrt2 %.4f) lambda_av"
              " %.4f (%.4f)" % (t, mean, lo, hi, rms, A / math.sqrt(2), lam, LAMBDA))
        check.that(abs(rms / (A / math.sqrt(2)) - 1) < 0.03,
                   "t %g: rms amplitude A/sqrt(2) within 3%%" % t)
        check.that(abs(lam / LAMBDA - 1) < 0.03, "t %g: lambda_av within 3%%" % t)
        check.that(abs((hi - lo) / (2 * A) - 1) < 0.05, "t %g: max - min 2A within 5%%" % t)
    cel, _ = bc.series(c, "bed", "celerity")
    check.that(len(cel) == 1 and cel[0][:2] == [1.0, 1.0], "one celerity at t = 1, lag 1")
    if cel:
        print("  celerity %.4f (%.4f)" % (cel[0][3], C))
        check.that(abs(cel[0][3] / C - 1) < 0.03, "celerity within 3%")

    serial = {f: bc.series(c, *f)[0] for f in FILES}
    # In four along y the upper two processors hold no particle
    for parts in ((2, 1, 1), (1, 1, 2), (1, 4, 1)):
        p = make("synthetic-%d%d%d" % parts, decompose=parts)
        np = parts[0] * parts[1] * parts[2]
        bc.post_process(p, np=np)
        worst = 0
        same = True
        for f in FILES:
            other = bc.series(p, *f)[0]
            same = same and len(other) == len(serial[f])
            for a, b in zip(serial[f], other):
                same = same and len(a) == len(b)
                worst = max([worst] + [abs(x - y) / max(1, abs(x)) for x, y in zip(a, b)])
        check.that(same and worst < 1e-10, "%d ranks split %s: every series equals serial"
                   " (max difference %.1e)" % (np, parts, worst))
    check.done()


if __name__ == "__main__":
    main()
