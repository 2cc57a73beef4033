# SPDX-License-Identifier: GPL-3.0-or-later
"""Energy never rises without external work.

A gas of spheres thrown about in a box (walls at y = 0 and 6, periodic in x
and z) under gravity, with many contacts.  The total energy kinetic +
elastic + gravitational potential, logged every step, never rises with
eps_d = 0.3 and mu_c = 0.4, and it falls (the contacts dissipate).  With
eps_d = 1 and mu_c = 0 nothing dissipates and the total stays constant to
the integrator's O(dt^2) error.
"""
import os
import random

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, DC, KN, N = 1.0, 0.1, 2.0e3, 60
L = (6.0, 6.0, 6.0)


def gas(seed):
    rnd = random.Random(seed)
    parts = []
    while len(parts) < N:
        d = rnd.choice((0.8, 1.0))
        x = tuple(rnd.uniform(0.5 * d + DC, L[k] - 0.5 * d - DC) if k == 1
                  else rnd.uniform(0, L[k]) for k in range(3))
        if all(dc.norm(min_image(dc.sub(x, p["x"]))) > 0.5 * (d + p["d"]) + DC for p in parts):
            parts.append(dict(x=x, d=d, U=tuple(rnd.uniform(-2, 2) for _ in range(3)),
                              omega=tuple(rnd.uniform(-2, 2) for _ in range(3))))
    return parts


def min_image(r):
    return tuple(r[k] - L[k] * round(r[k] / L[k]) if k != 1 else r[k] for k in range(3))


def energies(name, eps, mu):
    props = dc.properties("forceRange %r; kn %r; epsD %r; muC %r;" % (DC, KN, eps, mu),
                          rhoP=1.0, g=(0, -1.0, 0), extra="substepsPerContact 40;")
    c = dc.case("energy-" + name, (6, 6, 6), L, props, 4.0, 0.02)
    dc.write_state(c, gas(3))
    fc.run(c, ["demFoam"], "demFoam")
    pat = r"kinetic %s elastic %s potential %s" % ((r"([-0-9.eE+]+)",) * 3)
    import re
    with open(os.path.join(c, "log.demFoam")) as f:
        rows = re.findall(pat, f.read())
    contacts = dc.log_values(c, "demFoam", r"substeps, (\d+) contacts")
    return [sum(float(v) for v in r) for r in rows], sum(contacts)


def main():
    check = fc.Check("energy")
    E, contacts = energies("dissipative", 0.3, 0.4)
    rise = max((E[k + 1] - E[k]) / abs(E[0]) for k in range(len(E) - 1))
    print("  dissipative: %d steps, %d contacts counted, E %.6g -> %.6g, largest rise %.2e"
          % (len(E), contacts, E[0], E[-1], rise))
    check.that(contacts > 100, "dissipative: many contacts (%d)" % contacts)
    check.that(rise <= 1e-12, "dissipative: total energy never rises (largest step change"
               " %.2e of E0)" % rise)
    check.that(E[-1] < 0.5 * E[0], "dissipative: energy falls (%.3g of E0)" % (E[-1] / E[0]))

    E, contacts = energies("elastic", 1.0, 0.0)
    drift = max(abs(e - E[0]) for e in E) / abs(E[0])
    print("  elastic: %d contacts counted, largest deviation %.2e of E0" % (contacts, drift))
    check.that(drift < 2e-3, "elastic: total energy constant within 0.2%% (%.2e)" % drift)
    check.done()


if __name__ == "__main__":
    main()
