# SPDX-License-Identifier: GPL-3.0-or-later
"""u_tau and the flow parameters of laminar channels, exact.

A closed channel (L_y = 2h) holds the laminar profile (cell averages of
u = 3/2 U_b (2y/h - y^2/h^2), so that their sum is U_b L_y) plus a fluctuation
u' = a sin(2 pi x/L_x), v' = b (y/h - 1) sin(2 pi x/L_x) whose Reynolds
stress -<u'v'> = ab/2 (1 - y/h) is linear, so the total shear stress is
(3 nu U_b/h + ab/2)(1 - y/h): u_tau^2 = 3 nu U_b/h + ab/2 exactly.  An open
channel (depth h) holds the half profile: u_tau^2 = 3 nu U_b/h.  With no
particles the bed height is the bottom, and u_b, Re_b = 2 H u_b/nu
(H = h closed, h open), Re_tau = u_tau h_f/nu, Theta = u_tau^2/u_g^2,
Ga = u_g D/nu and H/D follow from the inputs: all to 1e-10.  The closed
channel on 2 ranks split in y gives the same row.
"""
import math

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

NU, UB, D, A, B = 0.01, 1.0, 0.5, 0.2, 0.1
RHOP, RHOF, G = 2.5, 1.0, 1.0


def velocity(n, L, h, fluct):
    """Cell averages in y of the laminar profile of wall distance h (wall
    at y = 0), plus the fluctuation, at the cell centres in x and z."""
    dy = L[1] / n[1]
    F = lambda y: 1.5 * UB * (y * y / h - y ** 3 / (3 * h * h))   # noqa: E731
    out = []
    for k in range(n[2]):
        for j in range(n[1]):
            u = (F((j + 1) * dy) - F(j * dy)) / dy
            yc = (j + 0.5) * dy
            for i in range(n[0]):
                s = math.sin(2 * math.pi * (i + 0.5) / n[0]) if fluct else 0.0
                out.append((u + A * s, B * (yc / h - 1) * s, 0.0))
    return out


def make(name, n, L, h, channel, fluct, decompose=None):
    funcs = {"flow": ("bedFlowParameters", ["channel %s;" % channel, "D %r;" % D])}
    c = bc.case(name, n, L, funcs, decompose=decompose,
                cloud=bc.CLOUD.replace("g (0 -1 0)", "g (0 %r 0)" % -G))
    fc.write(c, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] %r;\n" % NU)
    cls, body = fc.field_file("[0 1 -1 0 0 0 0]", fc.vector_list(velocity(n, L, h, fluct)),
                              bc.dc.patches(), "vector")
    fc.write(c, "0/U", body, cls)
    bc.write_state(c, [], n, L)
    if decompose:
        fc.run(c, ["decomposePar", "-force"], "decomposePar")
        bc.write_decomposed_state(c, [], L, decompose)
    bc.post_process(c, np=2 if decompose else 1)
    rows, header = bc.series(c, "flow", "flowParameters")
    return rows, header


def expected(h, hf, H, extra):
    ut = math.sqrt(3 * NU * UB / h + extra)
    ug = math.sqrt((RHOP / RHOF - 1) * G * D)
    return {"h_b": 0.0, "h_f": hf, "u_b": UB, "Re_b": 2 * H * UB / NU, "u_tau": ut,
            "Re_tau": ut * hf / NU, "Theta": ut ** 2 / ug ** 2, "Ga": ug * D / NU,
            "H/D": H / D}


def compare(check, label, rows, header, exp):
    names = header.split()[2:]
    check.that(len(rows) == 1, "%s: one row" % label)
    for name, value in zip(names, rows[0][1:]):
        err = abs(value - exp[name]) / max(1.0, abs(exp[name]))
        print("  %s %s %.15g (exact %.15g)" % (label, name, value, exp[name]))
        check.that(err < 1e-10, "%s: %s exact to 1e-10 (error %.1e)" % (label, name, err))


def main():
    check = fc.Check("flowParameters")
    n, L = (8, 16, 4), (4.0, 2.0, 2.0)
    rows, header = make("flow-closed", n, L, 1.0, "closed", True)
    check.that(header.split()[1:] == ["time", "h_b", "h_f", "u_b", "Re_b", "u_tau",
                                      "Re_tau", "Theta", "Ga", "H/D"],
               "flowParameters.dat header")
    compare(check, "closed", rows, header, expected(1.0, 2.0, 1.0, A * B / 2))
    par, _ = make("flow-closed-121", n, L, 1.0, "closed", True, decompose=(1, 2, 1))
    diff = max(abs(a - b) / max(1, abs(a)) for a, b in zip(rows[0], par[0]))
    check.that(diff < 1e-12, "closed, 2 ranks split in y: the same row (max difference"
               " %.1e)" % diff)
    rows, header = make("flow-open", (8, 12, 4), (4.0, 1.0, 2.0), 1.0, "open", False)
    compare(check, "open", rows, header, expected(1.0, 1.0, 1.0, 0.0))
    check.done()


if __name__ == "__main__":
    main()
