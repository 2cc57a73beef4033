# SPDX-License-Identifier: GPL-3.0-or-later
"""Fixed particles stay put; particles can come from a plain text file.

The initial particles are read from constant/particles.dat (x y z d
[fixed]): a bottom layer fixed by the rule fixedBelow, one sphere in mid
air flagged fixed in the file, and free spheres, some falling onto the
fixed ones.  Under gravity the fixed spheres keep their positions exactly
and have zero velocity; the free ones fall (a free one high up moves by
exactly g' t^2 / 2), and one dropped on the fixed sphere in mid air comes
to rest on it at the overlap W/k_n.  With holdAll every sphere stays put.
"""

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, DC, G, T = 1.0, 0.1, 1.0, 3.0
L = (6.0, 8.0, 6.0)


def particles():
    rows = []
    for i in range(5):
        for k in range(5):
            rows.append((0.6 + 1.15 * i, 0.55, 0.6 + 1.15 * k, D, 0))   # bottom layer
    rows.append((3.0, 4.0, 3.0, D, 1))          # fixed in mid air
    rows.append((3.0, 5.3, 3.0, D, 0))          # falls onto it
    rows.append((1.2, 1.8, 1.2, D, 0))          # falls onto the bottom layer
    rows.append((5.0, 7.5, 5.0, 0.8, 0))        # free flight for t = T
    return rows


def run(name, extra=""):
    text = "# x y z d fixed\n" + "".join(
        "%r %r %r %r%s\n" % (r[0], r[1], r[2], r[3], " 1" if r[4] else "")
        for r in particles())
    init = ('initialParticles { type file; fixedBelow 1.0;'
            ' fileCoeffs { file "constant/particles.dat"; } }')
    props = dc.properties("forceRange %r; knByWeight 17000; epsD 0.3; muC 0.4;" % DC,
                          init, rhoP=2.5, rhoF=1.0, g=(0, -G, 0), buoyancy="yes",
                          extra=extra)
    c = dc.case("fixed-" + name, (6, 8, 6), L, props, T, 0.01,
                extra_files={"constant/particles.dat": text})
    fc.run(c, ["demFoam"], "demFoam")
    return dc.state(c, fc.latest_time(c))


def main():
    check = fc.Check("fixed")
    rows = particles()
    end = run("gravity")
    check.that(len(end) == len(rows), "all %d particles read from the file" % len(rows))
    fixed = [p for p in end if p["fixed"]]
    check.that(len(fixed) == 26, "26 fixed: 25 by fixedBelow, 1 by the file (%d)" % len(fixed))
    still = all(p["x"] == rows[p["id"]][:3] and p["U"] == (0, 0, 0) for p in fixed)
    check.that(still, "fixed particles keep their positions exactly, at rest")
    g_eff = G * 1.5 / 2.5
    fall = rows[-1][1] - end[-1]["x"][1]
    print("  free flight fall %.12f, expected %.12f" % (fall, 0.5 * g_eff * T ** 2))
    check.that(abs(fall / (0.5 * g_eff * T ** 2) - 1) < 1e-10,
               "free sphere falls (1 - rhoF/rhoP) g t^2 / 2")
    # At rest on the fixed sphere the overlap is W/k_n = D/17000 (knByWeight);
    # the bounces have died out long before t = T (damping rate 36/s)
    overlap = 4.0 + D + DC - end[-3]["x"][1]
    expect = D / 17000
    print("  sphere on the fixed one: overlap %.10e, W/k_n %.10e" % (overlap, expect))
    check.that(abs(overlap / expect - 1) < 1e-6,
               "sphere dropped on the fixed one rests on it at overlap W/k_n (to 1e-6: %.1e)"
               % (overlap / expect - 1))
    check.that(end[-2]["x"][1] > 0.55 + 0.5 * D, "sphere dropped on the fixed layer stays"
               " above it (y %.4f)" % end[-2]["x"][1])

    end = run("holdAll", "holdAll yes;")
    still = all(p["x"] == rows[p["id"]][:3] and p["U"] == (0, 0, 0) for p in end)
    check.that(still, "holdAll: every particle keeps its position, at rest")
    check.done()


if __name__ == "__main__":
    main()
