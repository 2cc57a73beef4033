# SPDX-License-Identifier: GPL-3.0-or-later
"""A sphere resting on the bottom wall under gravity: the penetration
Delta_c - gap settles to weight / k_n.

The weight is the submerged one (rhoP - rhoF) V |g| with buoyancy on and
rhoP V |g| with it off; with k_n = knByWeight W/D the penetration is
D/knByWeight.  Without forceRange the force range is one grid spacing.  Also: with nSubSteps auto the substep count is
ceil(deltaT substepsPerContact / T_c) for the shortest contact (two
particles of the smallest mass).
"""
import math

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, RHOP, RHOF, G, DC, EPS = 1.0, 2.5, 1.0, 1.0, 0.1, 0.3


def settle(name, contact, buoyancy, extra="", cells=4, rng=DC):
    """Penetration at rest; forceRange None: the default, one grid spacing."""
    force = "" if rng is None else " forceRange %r;" % rng
    rng = 4.0 / cells if rng is None else rng
    props = dc.properties(contact + force + " epsD %r; muC 0.4;" % EPS,
                          rhoP=RHOP, rhoF=RHOF, g=(0, -G, 0), buoyancy=buoyancy,
                          extra=extra)
    c = dc.case("resting-" + name, (cells,) * 3, (4.0, 4.0, 4.0), props, 1.0, 0.01)
    dc.write_state(c, [dict(x=(2.0, 0.5 * D + rng, 2.0), d=D)])
    fc.run(c, ["demFoam"], "demFoam")
    p = dc.state(c, fc.latest_time(c))[0]
    return rng - (p["x"][1] - 0.5 * D), c


def main():
    check = fc.Check("resting")
    V = math.pi / 6 * D ** 3
    kn = 1.0e4
    for buoyancy, rho in (("yes", RHOP - RHOF), ("no", RHOP)):
        overlap, c = settle("kn-" + buoyancy, "kn %r;" % kn, buoyancy)
        expect = rho * V * G / kn
        print("  kn, buoyancy %s: overlap %.10e, weight/kn %.10e" % (buoyancy, overlap, expect))
        check.that(abs(overlap / expect - 1) < 1e-6,
                   "buoyancy %s: overlap = weight/k_n (%.1e)" % (buoyancy, overlap / expect - 1))

    # Default force range: one grid spacing (0.5 here)
    overlap, c = settle("defaultRange", "kn %r;" % kn, "no", cells=8, rng=None)
    expect = RHOP * V * G / kn
    logged = dc.log_values(c, "demFoam", r"force range Delta_c (\S+) m")
    check.that(logged == [0.5] and abs(overlap / expect - 1) < 1e-6,
               "default force range = grid spacing %s: rests at y = D/2 + 0.5 - W/k_n"
               " (%.1e)" % (logged, overlap / expect - 1))

    ratio = 17000.0
    overlap, c = settle("knByWeight", "knByWeight %r;" % ratio, "yes",
                        extra="substepsPerContact 12;")
    print("  knByWeight %g: overlap %.10e, D/knByWeight %.10e" % (ratio, overlap, D / ratio))
    check.that(abs(overlap * ratio / D - 1) < 1e-6,
               "knByWeight: overlap = D/knByWeight (%.1e)" % (overlap * ratio / D - 1))

    # Substeps: shortest contact is between two spheres, m_eff = m/2
    m = RHOP * V
    kn = ratio * (RHOP - RHOF) * V * G / D
    Tc = dc.contact_duration(kn, m / 2, EPS)
    expect = math.ceil(0.01 * 12 / Tc)
    n = dc.log_values(c, "demFoam", r"(\d+) substeps")
    print("  auto substeps %s, expected %d" % (sorted(set(n)), expect))
    check.that(n and all(k == expect for k in n),
               "nSubSteps auto: %d substeps = ceil(deltaT 12 / T_c)" % expect)
    check.done()


if __name__ == "__main__":
    main()
