# SPDX-License-Identifier: GPL-3.0-or-later
"""q_p of particles with prescribed velocities, in a demFoam run, restarted.

Four spheres in separate wall-normal lanes (no contacts, no gravity) move
at constant velocities across the periodic boundaries while demFoam runs
with particleFlux and bedInterface at its write times.  At each write time
t, q_p in each streamwise column must equal the analytic slab volume of
each sphere at x0 + u t (wrapped) times u over dx L_z, and <q_p>_x =
sum V u/(L_x L_z), to 1e-12.  The run stops at t = 2 and is restarted to
t = 4: every write time from the start time 0 to 4 appears once in the
files (no gaps, no duplicates: the restart's start time 2 is analysed
again only where its row is missing, as after a run stopped between its
last write and the analysis), and the first file has its header line.
The restarted run's bed series (bedHeight, bedProfile, correlation,
celerity) equal an uninterrupted run's to the last bit, times included
(demFoam sets the time at a write to the value of its name, which a
restart reads).
"""
import math
import os

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

L = (8.0, 4.0, 2.0)
N = (16, 8, 4)
SPHERES = [
    dict(x=(1.0, 0.6, 1.0), d=0.7, U=(0.9, 0, 0)),
    dict(x=(7.8, 1.5, 0.3), d=0.6, U=(-1.3, 0, 0.4)),     # starts across x = 8
    dict(x=(4.2, 2.4, 1.9), d=0.8, U=(2.1, 0, -0.2)),     # across z = 2
    dict(x=(3.0, 3.4, 1.0), d=0.5, U=(0.0, 0, 0)),
]
CLOUD = """rhoP 2.5;
rhoF 0;
g (0 0 0);
buoyancy no;
nSubSteps 1;
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { forceRange 0.05; kn 1000; epsD 0.3; muC 0.4; }
"""


def cap(a, b, r):
    a, b = max(-r, min(r, a)), max(-r, min(r, b))
    return bc.PI * (r * r * (b - a) - (b ** 3 - a ** 3) / 3)


def exact_profile(t):
    h = L[0] / N[0]
    q = [0.0] * N[0]
    for p in SPHERES:
        r, u = p["d"] / 2, p["U"][0]
        xc = (p["x"][0] + u * t) % L[0]
        for image in (-L[0], 0, L[0]):
            for i in range(N[0]):
                a = i * h - (xc + image)
                q[i] += u * cap(a, a + h, r) / (h * L[2])
    return q


def exact_density(t):
    """<phi_p u_p>_xz per y-layer: the lanes do not move in y."""
    h = L[1] / N[1]
    f = [0.0] * N[1]
    for p in SPHERES:
        r, u, yc = p["d"] / 2, p["U"][0], p["x"][1]
        for j in range(N[1]):
            f[j] += u * cap(j * h - yc, (j + 1) * h - yc, r) / (L[0] * h * L[2])
    return f


def main():
    check = fc.Check("flux")
    funcs = {"flux": ("particleFlux", []), "bed": ("bedInterface", ["writeFields no;"])}
    c = bc.case("flux", N, L, funcs, endTime=2.0, deltaT=0.1, writeInterval=0.5,
                cloud=CLOUD)
    bc.write_state(c, SPHERES, N, L)
    fc.run(c, ["demFoam"], "demFoam")
    ctrl = os.path.join(c, "system", "controlDict")
    with open(ctrl) as f:
        text = f.read()
    with open(ctrl, "w") as f:
        f.write(text.replace("endTime 2.0;", "endTime 4.0;"))
    # As if the run had stopped after writing t = 2 but before the analysis
    # of it was complete (fluxProfile written, the others not): the restart
    # must analyse its start time, with no gap and no duplicate in any file
    for name, file in (("flux", "flux"), ("flux", "fluxDensity")):
        path = os.path.join(c, "postProcessing", name, "0", file + ".dat")
        with open(path) as f:
            lines = f.readlines()
        with open(path, "w") as f:
            f.writelines(lines[:-1])
    fc.run(c, ["demFoam"], "demFoam.restart")
    whole = bc.case("flux-whole", N, L, funcs, endTime=4.0, deltaT=0.1, writeInterval=0.5,
                    cloud=CLOUD)
    bc.write_state(whole, SPHERES, N, L)
    fc.run(whole, ["demFoam"], "demFoam")
    for file in ("bedHeight", "bedProfile", "correlation", "celerity"):
        a, b = bc.series(c, "bed", file)[0], bc.series(whole, "bed", file)[0]
        d = max([abs(x - y) for r, q in zip(a, b) for x, y in zip(r, q)] + [0.0])
        check.that(len(a) == len(b) and d == 0, "%s: the restarted run's rows are the "
                   "uninterrupted run's (%d and %d rows, largest difference %.1e)"
                   % (file, len(a), len(b), d))

    mean = sum(bc.sphere_volume(p["d"]) * p["U"][0] for p in SPHERES) / (L[0] * L[2])
    rows, header = bc.series(c, "flux", "flux")
    profiles, _ = bc.series(c, "flux", "fluxProfile")
    times = [0.5 * k for k in range(9)]
    check.that(header.split()[1:] == ["time", "mean", "min", "max"], "flux.dat header")
    densities, dheader = bc.series(c, "flux", "fluxDensity")
    check.that([r[0] for r in rows] == times and [r[0] for r in profiles] == times
               and [r[0] for r in densities] == times,
               "flux, fluxProfile and fluxDensity rows at each write time 0, 0.5, .. 4 once,"
               " across a restart after a partial analysis (%s, %s)"
               % ([r[0] for r in profiles], [r[0] for r in densities]))
    check.that(dheader.split()[1:3] == ["time", "<phi_p"] and len(dheader.split()) == 7 + N[1],
               "fluxDensity.dat header names the y of each layer (%s)" % dheader)
    heights, _ = bc.series(c, "bed", "bedHeight")
    check.that([r[0] for r in heights] == times, "bedHeight rows at each write time once")
    cel, _ = bc.series(c, "bed", "celerity")
    check.that([r[0] for r in cel] == times[1:] and all(r[1] == 0.5 for r in cel),
               "celerity at each write time after the first, over a lag of 0.5 (the"
               " restart takes its first profile from bedProfile.dat)")
    check.that(sorted(os.listdir(os.path.join(c, "postProcessing", "flux"))) == ["0", "2"],
               "one folder per start time (0, 2)")
    worst_mean = max(abs(r[1] - mean) for r in rows) / abs(mean)
    print("  <q_p>_x %.15g, sum V u/(Lx Lz) %.15g" % (rows[0][1], mean))
    check.that(worst_mean < 1e-12, "<q_p>_x = sum V u/(L_x L_z) at every time"
               " (max relative error %.1e)" % worst_mean)
    scale = max(abs(v) for v in exact_profile(0))
    worst = 0
    for row in profiles:
        q = exact_profile(row[0])
        worst = max([worst] + [abs(a - b) / scale for a, b in zip(row[1:], q)])
        if abs(row[0] - 1.5) < 1e-9:
            lo, hi = rows[times.index(1.5)][2:4]
            check.that(abs(lo - min(q)) < 1e-12 * scale and abs(hi - max(q)) < 1e-12 * scale,
                       "t 1.5: min and max over x")
    check.that(len(profiles) == len(times) and worst < 1e-12,
               "q_p(x) per column = analytic slab volumes at x0 + u t (max error %.1e)"
               % worst)
    f0 = exact_density(0)
    dscale = max(abs(v) for v in f0)
    dworst = max(abs(a - b) / dscale for row in densities for a, b in zip(row[1:], f0))
    check.that(dworst < 1e-12, "<phi_p u_p>_xz(y) per layer = analytic layer volumes"
               " (max error %.1e)" % dworst)
    h = L[1] / N[1]
    isum = max(abs(sum(row[1:]) * h - mean) for row in densities) / abs(mean)
    check.that(isum < 1e-12, "the flux density integrates over y to <q_p>_x (%.1e)" % isum)
    check.done()


if __name__ == "__main__":
    main()
