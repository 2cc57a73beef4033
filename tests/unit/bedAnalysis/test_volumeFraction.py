# SPDX-License-Identifier: GPL-3.0-or-later
"""phi_p: exact sphere-cell volume fractions.

Spheres cut by cells in every way: their cells sum to the sphere volume to
1e-6 relative (the cells' values telescope, so to round-off); a sphere cut
by a periodic boundary (its images) and, on 2 ranks, one cut by the
processor boundary also sum to their volumes.  One cell value against an
analytic reference: a sphere centred on a grid node fills each of its 8
octant cells with V/8 when the cells contain it (D < 2 dx), and a cell
wholly inside a sphere is 1.
"""
import os
import shutil

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

N, L = (16, 12, 8), (4.0, 3.0, 2.0)   # dx = 0.25
H = 0.25
SPHERES = [
    dict(x=(1.03, 1.17, 0.61), d=0.93),     # inside, cut by many cells
    dict(x=(3.1, 2.2, 1.4), d=0.37),        # small
    dict(x=(0.05, 0.9, 1.0), d=0.6),        # cut by the periodic x boundary
    dict(x=(2.5, 1.0, 1.97), d=0.5),        # cut by the periodic z boundary
    dict(x=(1.995, 2.3, 0.5), d=0.7),       # cut by the processor boundary x = 2
]
NODE = dict(x=(2.25, 0.5, 1.5), d=0.4)      # on a node: octants V/8
BIG = dict(x=(1.0, 2.2, 1.3), d=1.2)        # holds the cell around its centre


def cell(x):
    return tuple(int(x[d] // H) for d in range(3))


def check_case(check, c, time, label):
    phi = fc.read_internal(c, time, "phi_p")
    total = sum(phi) * H ** 3
    parts = SPHERES + [NODE, BIG]
    exact = sum(bc.sphere_volume(p["d"]) for p in parts)
    print("  %s: sum of phi_p dV %.15g, spheres %.15g" % (label, total, exact))
    check.that(abs(total / exact - 1) < 1e-6, "%s: cells sum to the spheres' volume"
               " to 1e-6 (error %.1e)" % (label, abs(total / exact - 1)))
    return phi


def index(ijk):
    return ijk[0] + N[0] * (ijk[1] + N[1] * ijk[2])


def cap(a, b, r):
    """Volume of a sphere of radius r (centre 0) between the planes a < b."""
    a, b = max(-r, min(r, a)), max(-r, min(r, b))
    return bc.PI * (r * r * (b - a) - (b ** 3 - a ** 3) / 3)


def check_slabs(check, phi, p):
    """Each layer of cells normal to x, y and z holds the sphere's slab."""
    r = p["d"] / 2
    worst = 0
    for d in range(3):
        for m in range(N[d]):
            got = sum(phi[i] for i in range(len(phi))
                      if (i // ([1, N[0], N[0] * N[1]][d])) % N[d] == m) * H ** 3
            a = m * H - p["x"][d]
            worst = max(worst, abs(got - cap(a, a + H, r)) / bc.sphere_volume(p["d"]))
    check.that(worst < 1e-8, "layers of cells in x, y and z hold the sphere's slabs"
               " (analytic) to 1e-8 of its volume (max error %.1e)" % worst)


def main():
    check = fc.Check("volumeFraction")
    funcs = {"bed": ("bedInterface", [])}
    c = bc.case("volumeFraction", N, L, funcs, decompose=(2, 1, 1))
    bc.write_state(c, SPHERES + [NODE, BIG], N, L)
    bc.post_process(c)
    phi = check_case(check, c, "0", "serial")

    # One sphere at a time: its own sum, and the octant and interior values
    for k, p in enumerate(SPHERES):
        c1 = bc.case("volumeFraction-%d" % k, N, L, funcs)
        bc.write_state(c1, [p], N, L)
        bc.post_process(c1)
        one = fc.read_internal(c1, "0", "phi_p")
        err = abs(sum(one) * H ** 3 / bc.sphere_volume(p["d"]) - 1)
        check.that(err < 1e-6, "sphere %d at %s, d %g: sum to 1e-6 (error %.1e)"
                   % (k, p["x"], p["d"], err))
        if k == 0:
            check_slabs(check, one, p)
    v8 = bc.sphere_volume(NODE["d"]) / 8 / H ** 3
    i, j, k = cell(NODE["x"])
    octs = [phi[index((i - a, j - b, k - e))] for a in (0, 1) for b in (0, 1) for e in (0, 1)]
    err = max(abs(o / v8 - 1) for o in octs)
    check.that(err < 1e-8, "sphere on a node: each octant cell V/8 (max error %.1e)" % err)
    inner = phi[index(cell(BIG["x"]))]
    check.that(abs(inner - 1) < 1e-12, "cell inside a sphere: 1 (%.15g)" % inner)
    for p in (SPHERES[2], SPHERES[3]):
        ijk = cell(p["x"])
        wrapped = [list(ijk) for _ in range(1)]
        d = 0 if p is SPHERES[2] else 2
        wrapped[0][d] = 0 if ijk[d] == N[d] - 1 else N[d] - 1
        check.that(phi[index(wrapped[0])] > 0, "periodic image of the sphere at %s"
                   " fills the cell across the boundary" % (p["x"],))

    # 2 ranks, the processor boundary at x = 2 cutting a sphere
    shutil.rmtree(os.path.join(c, "postProcessing"))   # else: times already recorded
    os.remove(os.path.join(c, "0", "phi_p"))
    fc.run(c, ["decomposePar", "-force"], "decomposePar")
    bc.write_decomposed_state(c, SPHERES + [NODE, BIG], L, (2, 1, 1))
    fc.run(c, ["postProcess"], "postProcess-parallel", np=2)
    fc.run(c, ["reconstructPar", "-withZero", "-fields", "(phi_p)"], "reconstructPar")
    par = check_case(check, c, "0", "2 ranks")
    diff = max(abs(a - b) for a, b in zip(phi, par))
    check.that(diff < 1e-14, "2 ranks: every cell equals serial (max difference %.1e)" % diff)
    check.done()


if __name__ == "__main__":
    main()
