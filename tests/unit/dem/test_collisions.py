# SPDX-License-Identifier: GPL-3.0-or-later
"""Collisions in vacuum against the analytic linear spring-dashpot solution
(the spring-dashpot's exact solution).

Head-on binary collision and head-on wall collision: restitution = eps_d
within 0.5%, contact duration T_c = pi / sqrt(k/m_eff - (c_n/2m_eff)^2)
within 1% (from the free flights before and after, which are exact
straight lines); the same against the top wall, and with c_n given in SI
(restitution exp(-pi xi/sqrt(1 - xi^2)), xi = c_n/(2 sqrt(m k))).  Oblique wall collision in the sliding regime: with
eps_d = 1 the normal force never pulls, so the tangential impulse is
mu_c times the normal impulse; with eps_d = 0.3 it is mu_c times the
integral of |F_n|, known in closed form; the spin follows from the torque
r x F_t.  A collision with a fixed particle behaves as one with a wall.
The integrator is second order: over an 8-fold refinement from ~9 to ~70
substeps per contact the restitution error falls with observed order
>= 1.5.
"""
import math

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

D, RHO, KN, DC, MU = 1.0, 1.0, 1.0e4, 0.1, 0.4
M = dc.sphere_mass(D, RHO)
L = (8.0, 8.0, 8.0)


def run(name, particles, eps, endTime, deltaT, nSub, ct=None, cn=None):
    damping = "epsD %r;" % eps if cn is None else "cn %r;" % cn
    contact = "forceRange %r; kn %r; %s muC %r;%s" % (
        DC, KN, damping, MU, "" if ct is None else " ct %r;" % ct)
    c = dc.case("collision-" + name, (8, 8, 8), L,
                dc.properties(contact, nSubSteps=nSub), endTime, deltaT)
    dc.write_state(c, particles)
    fc.run(c, ["demFoam"], "demFoam")
    return dc.state(c, fc.latest_time(c)), float(fc.latest_time(c))


def binary(check):
    eps, v0, gap0 = 0.3, 1.0, DC + 0.0123
    a = dict(x=(3.0, 4.0, 4.0), d=D, U=(0.5 * v0, 0, 0))
    b = dict(x=(3.0 + D + gap0, 4.0, 4.0), d=D, U=(-0.5 * v0, 0, 0))
    end, T = run("binary", [a, b], eps, 0.05, 1e-3, 3)
    urel = end[1]["U"][0] - end[0]["U"][0]
    e = urel / v0
    gap_end = end[1]["x"][0] - end[0]["x"][0] - D
    duration = (T - (gap_end - DC) / urel) - (gap0 - DC) / v0
    Tc = dc.contact_duration(KN, M / 2, eps)
    print("  binary: restitution %.6f (eps_d %.3f), duration %.6e (analytic %.6e)"
          % (e, eps, duration, Tc))
    check.that(abs(e / eps - 1) < 5e-3, "binary: restitution within 0.5%% of eps_d (%.3e)"
               % (e / eps - 1))
    check.that(abs(duration / Tc - 1) < 1e-2, "binary: contact duration within 1%% (%.3e)"
               % (duration / Tc - 1))
    p = end[0]["U"][0] + end[1]["U"][0]
    check.that(abs(p) < 1e-12, "binary: momentum conserved (%.1e)" % p)


def wall(check, name, fixed_partner=False, top=False, cn=None):
    """Head-on onto the bottom (or top) wall, or onto a fixed sphere below."""
    eps, v0, gap0 = 0.3, 1.0, DC + 0.0171
    y0 = 2.0 if fixed_partner else 0.5 * D + gap0
    ball = dict(x=(4.0, y0, 4.0), d=D, U=(0, -v0, 0))
    if top:
        ball = dict(x=(4.0, L[1] - y0, 4.0), d=D, U=(0, v0, 0))
    parts = [ball]
    if fixed_partner:
        parts.append(dict(x=(4.0, y0 - D - gap0, 4.0), d=D, fixed=1))
    end, T = run(name, parts, eps, 0.05, 1e-3, 3, cn=cn)
    u = end[0]["U"][1] * (-1 if top else 1)
    e = u / v0
    y = L[1] - end[0]["x"][1] if top else end[0]["x"][1]
    gap_end = y - (y0 - gap0)
    duration = (T - (gap_end - DC) / u) - (gap0 - DC) / v0
    if cn is None:
        Tc = dc.contact_duration(KN, M, eps)
    else:
        # SI damping: restitution and duration from the damping ratio
        xi = cn / (2 * math.sqrt(M * KN))
        eps = math.exp(-math.pi * xi / math.sqrt(1 - xi ** 2))
        Tc = math.pi / math.sqrt(KN / M - (cn / (2 * M)) ** 2)
    print("  %s: restitution %.6f (analytic %.6f), duration %.6e (analytic %.6e)"
          % (name, e, eps, duration, Tc))
    check.that(abs(e / eps - 1) < 5e-3, "%s: restitution within 0.5%% (%.3e)"
               % (name, e / eps - 1))
    check.that(abs(duration / Tc - 1) < 1e-2, "%s: contact duration within 1%% (%.3e)"
               % (name, duration / Tc - 1))
    if fixed_partner:
        check.that(end[1]["x"] == parts[1]["x"] and end[1]["U"] == (0, 0, 0),
                   "%s: the fixed sphere did not move" % name)


def abs_normal_impulse(eps, v0):
    """Integral of |F_n| over a wall contact of a sphere of mass M."""
    xi = dc.damping_ratio(eps)
    w0 = math.sqrt(KN / M)
    beta, w = xi * w0, w0 * math.sqrt(1 - xi ** 2)
    theta = math.atan2(2 * beta * w, beta ** 2 - w ** 2)   # w t* where F_n = 0
    t = theta / w
    speed = abs(v0 * math.exp(-beta * t) * (math.cos(theta) - beta / w * math.sin(theta)))
    return M * (v0 + 2 * speed - eps * v0) if eps < 1 else 2 * M * v0


def oblique(check, eps, ct):
    v0, ut, gap0 = 1.0, 5.0, DC + 0.0171
    ball = dict(x=(4.0, 0.5 * D + gap0, 4.0), d=D, U=(ut, -v0, 0))
    end, _ = run("oblique-%g" % eps, [ball], eps, 0.05, 1e-3, 3, ct=ct)
    Jn = M * (end[0]["U"][1] + v0)
    Jt = M * (ut - end[0]["U"][0])
    expect = MU * abs_normal_impulse(eps, v0)
    # Still sliding at the end: contact point keeps moving forward
    slip = end[0]["U"][0] + 0.5 * D * end[0]["omega"][2]
    spin = end[0]["omega"][2]
    spin_expect = -0.5 * D * Jt / (0.1 * M * D ** 2)
    print("  oblique eps %.1f: Jt %.6f, Jn %.6f, Jt/Jn %.6f, mu int|Fn| %.6f, slip %.3f"
          % (eps, Jt, Jn, Jt / Jn, expect, slip))
    check.that(slip > 0, "oblique eps %.1f: sliding throughout (slip velocity %.3f > 0)"
               % (eps, slip))
    if eps == 1:
        check.that(abs(Jt / Jn / MU - 1) < 1e-9, "oblique eps 1: Jt = mu_c Jn (%.2e)"
                   % (Jt / Jn / MU - 1))
    check.that(abs(Jt / expect - 1) < 5e-3, "oblique eps %.1f: Jt = mu_c int|F_n| within"
               " 0.5%% (%.3e)" % (eps, Jt / expect - 1))
    check.that(abs(spin / spin_expect - 1) < 1e-9, "oblique eps %.1f: spin = r Jt / I (%.2e)"
               % (eps, spin / spin_expect - 1))


def order(check):
    eps, v0, gap0 = 0.3, 1.0, DC + 0.0123
    errs = []
    for nSub in (1, 8):
        a = dict(x=(3.0, 4.0, 4.0), d=D, U=(0.5 * v0, 0, 0))
        b = dict(x=(3.0 + D + gap0, 4.0, 4.0), d=D, U=(-0.5 * v0, 0, 0))
        end, _ = run("order-%d" % nSub, [a, b], eps, 0.05, 2e-3, nSub)
        errs.append(abs((end[1]["U"][0] - end[0]["U"][0]) / v0 / eps - 1))
    p = math.log(errs[0] / errs[1]) / math.log(8)
    print("  restitution error %.3e at %.1f and %.3e at %.1f substeps per contact: order %.2f"
          % (errs[0], dc.contact_duration(KN, M / 2, eps) / 2e-3, errs[1],
             dc.contact_duration(KN, M / 2, eps) / 2.5e-4, p))
    check.that(p >= 1.5, "second order: observed order %.2f >= 1.5" % p)


def main():
    check = fc.Check("collisions")
    binary(check)
    order(check)
    wall(check, "wall")
    wall(check, "topWall", top=True)
    wall(check, "wallSI", cn=20.0)
    wall(check, "fixedSphere", fixed_partner=True)
    oblique(check, 1.0, 100.0)
    oblique(check, 0.3, None)
    check.done()


if __name__ == "__main__":
    main()
