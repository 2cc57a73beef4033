# SPDX-License-Identifier: GPL-3.0-or-later
"""Periodic directions: free flight wraps around exactly, and collisions
act across the periodic boundaries (through the periodic images).

A free sphere crossing the x and z boundaries several times ends at
(x0 + U t) mod L.  Two spheres approaching each other across the x
boundary, and two across a z-x corner, collide with restitution eps_d.
The particle count is conserved.
"""
import math

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, KN, DC, EPS = 1.0, 1.0e4, 0.1, 0.3
L = (4.0, 4.0, 3.0)


def run(name, parts, endTime, deltaT=1e-3, nSub=3):
    props = dc.properties("forceRange %r; kn %r; epsD %r; muC 0.4;" % (DC, KN, EPS),
                          nSubSteps=nSub)
    c = dc.case("periodic-" + name, (4, 4, 3), L, props, endTime, deltaT)
    dc.write_state(c, parts)
    fc.run(c, ["demFoam"], "demFoam")
    return dc.state(c, fc.latest_time(c))


def main():
    check = fc.Check("periodic")

    x0, U, T = (3.5, 2.0, 0.5), (13.3, 0.0, -7.1), 1.0
    end = run("flight", [dict(x=x0, d=D, U=U)], T, deltaT=0.01, nSub=1)
    expect = tuple((x0[k] + U[k] * T) % L[k] for k in range(3))
    err = max(abs(a - b) for a, b in zip(end[0]["x"], expect))
    print("  free flight: %s, expected %s" % (end[0]["x"], expect))
    check.that(len(end) == 1 and err < 1e-10,
               "free flight wraps to (x0 + U t) mod L (error %.1e)" % err)
    check.that(all(0 <= end[0]["x"][k] < L[k] for k in (0, 2)),
               "centre stays inside [0, L) in x and z")

    # Head-on across x = 0; and along a diagonal across the z-x corner
    gap0, v = DC + 0.0123, 1.0
    for name, direction in (("x", (1.0, 0.0, 0.0)),
                            ("corner", (math.sqrt(0.5), 0.0, math.sqrt(0.5)))):
        s = 0.5 * (D + gap0)
        a = tuple((0.0 - s * direction[k]) % L[k] if k != 1 else 2.0 for k in range(3))
        b = tuple((0.0 + s * direction[k]) % L[k] if k != 1 else 2.0 for k in range(3))
        Ua = tuple(0.5 * v * c for c in direction)
        Ub = tuple(-0.5 * v * c for c in direction)
        end = run("collide-" + name, [dict(x=a, d=D, U=Ua), dict(x=b, d=D, U=Ub)], 0.05)
        urel = dc.dot(dc.sub(end[1]["U"], end[0]["U"]), direction)
        e = urel / v
        print("  across %s: restitution %.6f" % (name, e))
        check.that(len(end) == 2 and abs(e / EPS - 1) < 5e-3,
                   "collision across the %s boundary: restitution within 0.5%% of eps_d"
                   " (%.2e)" % (name, e / EPS - 1))
    check.done()


if __name__ == "__main__":
    main()
