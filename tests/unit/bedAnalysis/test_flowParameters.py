# SPDX-License-Identifier: GPL-3.0-or-later
"""The flow parameters of laminar channels against closed forms.

The bed shear stress is the streamwise momentum balance of the fluid above
the bed, tau_b = G h_f - tau_top, G the driving gradient of the written
drivingForce state (gradPStepAverage in <time>/uniform/
drivingForceProperties), tau_top = -nu du/dy at the top; u_tau = sqrt(tau_b),
Re_tau = u_tau h_f/nu, Theta = tau_b/u_g^2.  tau_fit is the line fitted to the
instantaneous total shear stress nu d<u>/dy - <u'v'>, extrapolated to h_b.

* Closed channel (walls at y = 0 and 2h, no particles), the steady laminar
  solution of the solver's second-order scheme: the parabola at the cell
  centres plus G dy^2/(8 nu), so that the wall flux nu u_N/(dy/2) is G h
  exactly; plus u' = a sin(2 pi x/L_x), v' = b (y/h - 1) sin(2 pi x/L_x),
  whose Reynolds stress -<u'v'> = ab/2 (1 - y/h) is linear.  Then
  tau_top = tau_b = G h, tau_fit = G h + ab/2 and
  u_b = G h^2/(3 nu) + G dy^2/(6 nu), all to 1e-13; on 2 ranks split in y
  the same row.
* Open channel (free-slip top, tau_top = 0), four times:
  0: the half profile (cell averages) with no driving state: tau_fit =
     3 nu u_b/h exactly, gradP, tau_b, u_tau, Re_tau, Theta nan, warned;
  1: the same with G = 3 nu u_b/h^2: tau_b = G h = tau_fit;
  2: a fixed bed (a layer of spheres on the bottom) under the half profile
     of G over its top plus the decaying mode A sin(3 pi eta/(2 H)), an exact
     transient of the same G (zero at the bed, free slip at the top): the
     stress profile is not linear and its fitted line extrapolates to a
     negative value, while the fully developed balance is tau_b = G h_f > 0
     (the fitted value clipped to zero gave u_tau = Theta = 0);
  3: the flow and G reversed: tau_b = -G h < 0 is written with its sign
     (u_tau = -sqrt(G h), Theta < 0) and warned of, not clipped.
"""
import math
import os

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

NU, UB, D, A, B = 0.01, 1.0, 0.5, 0.2, 0.1
RHOP, RHOF, G = 2.5, 1.0, 1.0
UG2 = (RHOP / RHOF - 1) * G * D
NAMES = ["h_b", "h_f", "u_b", "Re_b", "u_tau", "Re_tau", "Theta", "Ga", "H/D", "gradP",
         "tau_top", "tau_b", "tau_fit"]
MODE = -0.8     # amplitude of the transient mode at time 2 (in u_b)


def layers(n, L, profile, h=None):
    """Cell values (u, v, 0) from profile(j, y_centre) per y layer, plus the
    Reynolds-stress fluctuation of half-height h if given, in OpenFOAM's
    cell order."""
    dy = L[1] / n[1]
    out = []
    for k in range(n[2]):
        for j in range(n[1]):
            u = profile(j, (j + 0.5) * dy)
            yc = (j + 0.5) * dy
            for i in range(n[0]):
                s = math.sin(2 * math.pi * (i + 0.5) / n[0]) if h else 0.0
                out.append((u + A * s, B * (yc / h - 1) * s if h else 0.0, 0.0))
    return out


def half_profile(h, dy, ub, y0=0.0):
    """Cell averages of u = 3/2 ub (2 eta/h - eta^2/h^2), eta = y - y0 > 0
    (wall at y0, free slip at y0 + h), zero below y0."""
    F = lambda e: 1.5 * ub * (e * e / h - e ** 3 / (3 * h * h)) if e > 0 else 0.0  # noqa: E731
    return lambda j, yc: (F(min(h, (j + 1) * dy - y0)) - F(min(h, j * dy - y0))) / dy


def write_time(c, t, n, L, cells, patches, particles=(), gradP=None):
    cls, body = fc.field_file("[0 1 -1 0 0 0 0]", fc.vector_list(cells), patches, "vector")
    fc.write(c, "%s/U" % t, body, cls)
    bc.write_state(c, list(particles), n, L, time=t)
    if gradP is not None:
        fc.write(c, "%s/uniform/drivingForceProperties" % t,
                 "gradP (%r 0 0);\ngradPStepAverage (%r 0 0);\n" % (1.5 * gradP, gradP))


def make(name, n, L, channel, decompose=None):
    funcs = {"flow": ("bedFlowParameters", ["channel %s;" % channel, "D %r;" % D])}
    c = bc.case(name, n, L, funcs, decompose=decompose,
                cloud=bc.CLOUD.replace("g (0 -1 0)", "g (0 %r 0)" % -G))
    fc.write(c, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] %r;\n" % NU)
    return c


def run(c, decompose=None):
    if decompose:
        fc.run(c, ["decomposePar", "-force"], "decomposePar")
        bc.write_decomposed_state(c, [], c_L[c], decompose)
    out = bc.post_process(c, np=2 if decompose else 1).stdout
    rows, header = bc.series(c, "flow", "flowParameters")
    return rows, header, out


c_L = {}


def compare(check, label, row, exp, tol=1e-13):
    for name, value in zip(NAMES, row[1:]):
        if name not in exp:
            continue
        e = exp[name]
        if e is None:
            check.that(math.isnan(value), "%s: %s nan (%r)" % (label, name, value))
            continue
        err = abs(value - e) / max(1.0, abs(e))
        print("  %s %s %.15g (exact %.15g)" % (label, name, value, e))
        check.that(err < tol, "%s: %s exact to %g (error %.1e)" % (label, name, tol, err))


def common(hb, hf, H, ub):
    ug = math.sqrt(UG2)
    return {"h_b": hb, "h_f": hf, "u_b": ub, "Re_b": 2 * H * ub / NU, "Ga": ug * D / NU,
            "H/D": H / D}


def driven(tau_b, hf, gp, tau_top):
    ut = math.copysign(math.sqrt(abs(tau_b)), tau_b)
    return {"gradP": gp, "tau_top": tau_top, "tau_b": tau_b, "u_tau": ut,
            "Re_tau": ut * hf / NU, "Theta": tau_b / UG2}


def closed(check):
    n, L, h = (8, 16, 4), (4.0, 2.0, 2.0), 1.0
    dy = L[1] / n[1]
    gp = 3 * NU * UB / h ** 2
    # The discrete steady solution: the parabola at the centres + G dy^2/(8 nu)
    profile = lambda j, y: gp / (2 * NU) * y * (2 * h - y) + gp * dy ** 2 / (8 * NU)  # noqa: E731
    cells = layers(n, L, profile, h)
    ub = gp * h * h / (3 * NU) + gp * dy ** 2 / (6 * NU)
    exp = dict(common(0.0, 2 * h, h, ub), tau_fit=gp * h + A * B / 2,
               **driven(gp * h, 2 * h, gp, gp * h))
    rows = {}
    for name, dec in (("flow-closed", None), ("flow-closed-121", (1, 2, 1))):
        c = make(name, n, L, "closed", dec)
        c_L[c] = L
        write_time(c, "0", n, L, cells, bc.dc.patches(), gradP=gp)
        rows[name], header, _ = run(c, dec)
    check.that(header.split()[1:] == ["time"] + NAMES, "flowParameters.dat header")
    check.that(len(rows["flow-closed"]) == 1, "closed: one row")
    compare(check, "closed", rows["flow-closed"][0], exp)
    diff = max(abs(a - b) / max(1, abs(a)) for a, b in zip(rows["flow-closed"][0],
                                                           rows["flow-closed-121"][0]))
    check.that(diff < 1e-12, "closed, 2 ranks split in y: the same row (max difference"
               " %.1e)" % diff)


def bed_layer(L):
    """Spheres of D in a square array of spacing D on the bottom wall."""
    nx, nz = int(round(L[0] / D)), int(round(L[2] / D))
    return [dict(x=((i + 0.5) * D, 0.5 * D, (k + 0.5) * D), d=D, fixed=1)
            for i in range(nx) for k in range(nz)]


def open_channel(check):
    n, L, h = (16, 24, 8), (4.0, 2.0, 2.0), 2.0
    dy = L[1] / n[1]
    patches = dict(bc.dc.patches(), ymax=("ymax", "patch"))   # slip at the top
    c = make("flow-open", n, L, "open")
    gp = 3 * NU * UB / h ** 2
    half = layers(n, L, half_profile(h, dy, UB))
    write_time(c, "0", n, L, half, patches)
    write_time(c, "1", n, L, half, patches, gradP=gp)
    # Time 2: the half profile of gp2 over the layer's top y_w plus the mode
    yw, Hw = D, L[1] - D
    gp2 = 3 * NU * UB / Hw ** 2
    k = 1.5 * math.pi / Hw
    F = lambda e: gp2 / (2 * NU) * (Hw * e * e - e ** 3 / 3) - MODE * math.cos(k * e) / k  # noqa
    prof = lambda j, yc: (F(max(0.0, (j + 1) * dy - yw)) - F(max(0.0, j * dy - yw))) / dy  # noqa
    write_time(c, "2", n, L, layers(n, L, prof), patches, bed_layer(L), gradP=gp2)
    write_time(c, "3", n, L, [(-u, -v, w) for u, v, w in half], patches, gradP=-gp)
    rows, header, out = run(c)
    check.that([r[0] for r in rows] == [0.0, 1.0, 2.0, 3.0], "open: one row per time")
    if len(rows) != 4:
        return
    base = common(0.0, h, h, UB)
    nan = {q: None for q in ("gradP", "tau_b", "u_tau", "Re_tau", "Theta")}
    compare(check, "open t 0 (no driving state)",
            rows[0], dict(base, tau_fit=3 * NU * UB / h, **nan))
    check.that(abs(rows[0][NAMES.index("tau_top") + 1]) < 1e-15, "open: tau_top 0 at the "
               "free-slip top (%.1e)" % rows[0][NAMES.index("tau_top") + 1])
    check.that("no keyword 'gradPStepAverage'" in out and "are nan at time 0" in out,
               "open t 0: the missing driving gradient is warned of")
    compare(check, "open t 1", rows[1], dict(base, tau_fit=3 * NU * UB / h,
                                             **driven(gp * h, h, gp, 0.0)))
    # Time 2: the fitted line goes negative, the balance does not
    r = dict(zip(NAMES, rows[2][1:]))
    phi = lambda y: math.pi * (0.25 * D * D - (y - 0.5 * D) ** 2) / (D * D)  # noqa: E731
    hb0 = 0.5 * D + math.sqrt(0.25 * D * D - 0.1 * D * D / math.pi)       # phi = 0.1
    print("  open t 2: h_b %.4f (plane solid fraction 0.1 at %.4f), tau_fit %.4g, tau_b %.4g"
          % (r["h_b"], hb0, r["tau_fit"], r["tau_b"]))
    check.that(abs(phi(hb0) - 0.1) < 1e-12 and abs(r["h_b"] / hb0 - 1) < 0.1,
               "open t 2: the layer's h_b %.4f within 10%% of %.4f" % (r["h_b"], hb0))
    check.that(abs(r["h_f"] + r["h_b"] - L[1]) < 1e-12, "open t 2: h_f = L_y - h_b")
    check.that(r["tau_fit"] < 0, "open t 2: the fitted stress extrapolates below zero (%.3g)"
               % r["tau_fit"])
    compare(check, "open t 2 (bed, transient)", rows[2],
            driven(gp2 * r["h_f"], r["h_f"], gp2, 0.0), tol=1e-13)
    compare(check, "open t 3 (reversed)", rows[3],
            dict(common(0.0, h, h, -UB), tau_fit=-3 * NU * UB / h, **driven(-gp * h, h, -gp, 0.0)))
    check.that("is not positive" in out and "at time 3" in out,
               "open t 3: the negative bed shear stress is warned of")


def main():
    check = fc.Check("flowParameters")
    closed(check)
    open_channel(check)
    check.done()


if __name__ == "__main__":
    main()
