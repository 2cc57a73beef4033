# SPDX-License-Identifier: GPL-3.0-or-later
"""Bed generation: 2000 spheres placed at random settle into a bed.

With the paper's contact parameters (k_n = 17000 submerged weight / D,
eps_d = 0.3, mu_c = 0.4, Delta_c = D/10) the run stops on its own when the
kinetic energy falls below the threshold (E_kin < 1e-4 sum W D: the bed
then only creeps, as a purely viscous tangential force lets it).  Checks:
no particle lost or outside the domain; the solid fraction of the bed's
interior (2 D above the wall to 2 D below the surface; exact sphere-slab
volumes) lies in [0.55, 0.64] for the spheres as the contacts see them,
of diameter D + Delta_c (spheres at rest keep a gap of about Delta_c, so
the fraction of the spheres proper is (D/(D + Delta_c))^3 of that, about
0.47, like the paper's own beds); the largest penetration is a few percent
of Delta_c (below 5%) and at least the weight of one sphere over k_n
(every pair and every particle against the wall are measured); the
bed is written at rest as the state of time 0; the total energy never
rises; the same seed gives the same placement and another seed another.
"""
import math
import os
import re

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, N, DC, RATIO = 1.0, 2000, 0.1, 17000.0
L = (14.0, 32.0, 14.0)


def props(seed, settle=True):
    init = """initialParticles
{
    type random;
    randomCoeffs { nParticles %d; diameters (%r); boxMin (0 0 0); boxMax (%r 30 %r);
                   seed %d; }
}
""" % (N, D, L[0], L[2], seed)
    if settle:
        init += "settle { kineticEnergyRatio 1e-4; }\n"
    return dc.properties("forceRange %r; knByWeight %r; epsD 0.3; muC 0.4;" % (DC, RATIO),
                         init, rhoP=2.5, rhoF=1.0, g=(0, -1.0, 0), buoyancy="yes")


def slab_volume(y, r, a, b):
    """Volume of the sphere (centre height y, radius r) between heights a and b."""
    def below(h):   # volume of the part below height h
        t = max(-r, min(r, h - y))
        return math.pi * (r * r * (t + r) - (t ** 3 + r ** 3) / 3)
    return below(b) - below(a)


def max_overlap(parts):
    """Largest Delta_c - gap over every particle pair (periodic in x and z)
    and over the particles against the bottom wall: (pairs, wall)."""
    pair = 0.0   # a pair too far apart in y alone has Delta_c - gap <= 0
    for i, p in enumerate(parts):
        xi, ri = p["x"], 0.5 * p["d"]
        for q in parts[i + 1:]:
            dy = q["x"][1] - xi[1]
            if abs(dy) >= DC + ri + 0.5 * q["d"]:
                continue
            dx, _, dz = dc.fc.nearest_image(xi, q["x"], L)
            pair = max(pair, DC - (math.sqrt(dx * dx + dy * dy + dz * dz) - ri - 0.5 * q["d"]))
    wall = max(DC - (p["x"][1] - 0.5 * p["d"]) for p in parts)
    return pair, wall


def main():
    check = fc.Check("settle")

    # Placement is reproducible from the seed
    placed = []
    for name, seed in (("seed1a", 1), ("seed1b", 1), ("seed2", 2)):
        c = dc.case("settle-" + name, (14, 32, 14), L, props(seed, False), 0.1, 0.1)
        fc.run(c, ["demFoam"], "demFoam")
        placed.append([p["x"] for p in dc.state(c, "0.1")])
    check.that(placed[0] == placed[1], "same seed, same placement")
    check.that(placed[0] != placed[2], "another seed, another placement")

    c = dc.case("settle-bed", (14, 32, 14), L, props(1), 100.0, 0.1, writeInterval=10)
    proc = fc.run(c, ["demFoam"], "demFoam")
    t = fc.latest_time(c)
    settled = "settle: settled at time" in proc.stdout
    print("  settled at time %s after %.0f s wall time" % (t, proc.wall))
    check.that(settled and float(t) < 100, "the bed settles (kinetic energy threshold) at"
               " t = %s" % t)

    with open(os.path.join(c, "log.demFoam")) as f:
        rows = re.findall(r"kinetic (\S+) elastic (\S+) potential (\S+)", f.read())
    E = [sum(float(v) for v in r) for r in rows]
    rise = max(E[k + 1] - E[k] for k in range(len(E) - 1)) / E[0]
    check.that(rise <= 0, "energy (kinetic + elastic + potential) never rises over %d steps"
               " (largest change %.1e of E0)" % (len(E), rise))

    parts = dc.state(c, t)
    inside = all(0 <= p["x"][k] < L[k] for p in parts for k in (0, 2)) and all(
        0.5 * p["d"] - DC <= p["x"][1] <= L[1] - 0.5 * p["d"] for p in parts)
    check.that(len(parts) == N and inside, "all %d particles inside the domain (%d)"
               % (N, len(parts)))

    top = sorted(p["x"][1] for p in parts)[-int(0.02 * N)]   # near the surface
    a, b = 2 * D, top - 2 * D
    def fraction(grow):
        solid = sum(slab_volume(p["x"][1], 0.5 * (p["d"] + grow), a, b) for p in parts)
        return solid / (L[0] * L[2] * (b - a))
    contact, proper = fraction(DC), fraction(0)
    print("  bed surface near y = %.2f; solid fraction in %.1f < y < %.1f: %.4f of the"
          " contact spheres (D + Delta_c), %.4f of the spheres" % (top, a, b, contact, proper))
    check.that(0.55 <= contact <= 0.64, "solid fraction %.3f (spheres of D + Delta_c) in"
               " [0.55, 0.64]" % contact)

    pair, wall = (v / DC for v in max_overlap(parts))
    worst = max(pair, wall)
    logged = dc.log_values(c, "demFoam", r"max overlap/Delta_c ([-0-9.eE+]+)")[-1]
    print("  largest penetration %.4f Delta_c (pairs %.4f, wall %.4f; log %.4f); one weight"
          " / k_n is %.5f Delta_c" % (worst, pair, wall, logged, D / RATIO / DC))
    check.that(D / RATIO / DC <= worst < 0.05,
               "largest penetration %.4f Delta_c: between weight/k_n and 5%%" % worst)
    check.that(abs(worst - logged) < 1e-6, "logged largest penetration matches the positions")

    bed = dc.state(c, "0")
    check.that(len(bed) == N and all(p["U"] == (0, 0, 0) for p in bed)
               and [p["x"] for p in bed] == [p["x"] for p in parts],
               "settled bed written at rest as the state of time 0")
    check.done()


if __name__ == "__main__":
    main()
