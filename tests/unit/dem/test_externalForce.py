# SPDX-License-Identifier: GPL-3.0-or-later
"""The external force and torque (the hydrodynamic coupling's path), held
constant over the substeps of each step.

A test driver (tests/unit/dem/demExternalForceTest, built here with wmake) sets
through demCloud::externalForce() and externalTorque() the force (k + 1) F
and the torque (k + 1) T on the particle of id k before every step.

* Free flight in vacuum (no gravity): three spheres far from each other and
  from the walls, with initial velocities and spins, under F along x and z
  (the periodic directions, so that they wrap around) and T.  After 5000
  substeps (and many list rebuilds, which reorder the particles) each has
  U = U0 + (k + 1) F t / m and omega = omega0 + (k + 1) T t / I,
  I = m D^2 / 10, to round-off, and x = x0 + U0 t + (k + 1) F t^2 / (2 m)
  modulo the periods.  On 2 ranks split in x (the spheres migrate between
  the processors with their forces) the result is the serial one to the
  last bit.
* Twelve spheres from rest on tracks of their own (along x, 1.5 apart in y
  and z), so that the vector kicks (eight particles at once, where the CPU
  has AVX-512) carry the external force and torque: the same analytic
  flight, and 'vectorise no' (every particle one by one) gives the same
  bits.  The output says which kicks ran: on a CPU without AVX-512 both
  runs use the scalar kicks and that comparison cannot fail.
* A sphere resting on the bottom wall under gravity and an extra downward
  external force F settles at the penetration (W + F) / k_n.
"""
import math
import os
import subprocess

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

DRIVER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "demExternalForceTest")
D, RHOP, KN, DC = 1.0, 2.5, 1.0e4, 0.1
L = (6.0, 6.0, 6.0)
M = dc.sphere_mass(D, RHOP)
I = 0.1 * M * D ** 2


def vec(v):
    return "(%r %r %r)" % tuple(v)


def build():
    proc = subprocess.run(["wmake", DRIVER], cwd=fc.PROJECT, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    return proc.returncode == 0, proc.stdout[-3000:]


def check_flight(check, tag, parts, state, F, T, t):
    errU, errW, errX = 0.0, 0.0, 0.0
    for k, (p0, p) in enumerate(zip(parts, state)):
        U0 = p0.get("U", (0, 0, 0))
        w0 = p0.get("omega", (0, 0, 0))
        U = tuple(U0[a] + (k + 1) * F[a] * t / M for a in range(3))
        w = tuple(w0[a] + (k + 1) * T[a] * t / I for a in range(3))
        x = tuple(p0["x"][a] + U0[a] * t + (k + 1) * F[a] * t * t / (2 * M)
                  for a in range(3))
        x = (x[0] % L[0], x[1], x[2] % L[2])
        errU = max(errU, dc.norm(dc.sub(p["U"], U)) / dc.norm(U))
        errW = max(errW, dc.norm(dc.sub(p["omega"], w)) / dc.norm(w))
        errX = max(errX, max(min(abs(p["x"][a] - x[a]), L[a] - abs(p["x"][a] - x[a]))
                             for a in range(3)))
        print("  %s, id %d: U %s (expected %s), omega %s (expected %s)"
              % (tag, k, p["U"], U, p["omega"], w))
    check.that(errU < 1e-11, "%s: U = U0 + (k + 1) F t / m to round-off (relative %.1e)"
               % (tag, errU))
    check.that(errW < 1e-11, "%s: omega = omega0 + (k + 1) T t / I, I = m D^2 / 10, to "
               "round-off (relative %.1e)" % (tag, errW))
    check.that(errX < 1e-9, "%s: x = x0 + U0 t + (k + 1) F t^2 / (2 m), wrapped (largest "
               "error %.1e)" % (tag, errX))


def flight_run(name, parts, F, T, t, ranks=1, state=True, extra=""):
    """The three spheres from a state (with U0, omega0) or from a file (at rest):
    the last time, the state then, particles per processor at the start and the
    end (2 ranks)."""
    init = ""
    if not state:
        init = ('initialParticles { type file; fileCoeffs { file "constant/particles.dat"; } }')
    props = dc.properties("forceRange %r; kn %r; epsD 0.3; muC 0.4;" % (DC, KN), init,
                          rhoP=RHOP, nSubSteps=25, extra=extra)
    files = None if state else {"constant/particles.dat": "".join(
        "%r %r %r %r\n" % (p["x"] + (p["d"],)) for p in parts)}
    c = dc.case("externalForce-" + name, (6, 6, 6), L, props, t, 0.01,
                decompose=(2, 1, 1) if ranks > 1 else None, extra_files=files)
    if state:
        dc.write_state(c, parts)
    if ranks > 1:
        fc.run(c, ["decomposePar"], "decomposePar")
    fc.run(c, ["demExternalForceTest", "-force", vec(F), "-torque", vec(T)],
           "demExternalForceTest", np=ranks)
    end = fc.latest_time(c if ranks == 1 else os.path.join(c, "processor0"))
    per = None
    if ranks > 1:
        # At the start from the positions (the boxes split x at L/2)
        per = [sum(1 for p in parts if (p["x"][0] >= 0.5 * L[0]) == q) for q in range(ranks)]
        per.append([len(dc.read_field(os.path.join(c, "processor%d" % q), end, "id"))
                    for q in range(ranks)])
        print("  %s: particles per processor at the start %s, at the end %s"
              % (name, per[:ranks], per[ranks]))
        fc.run(c, ["reconstructPar", "-latestTime"], "reconstructPar")
    end = fc.latest_time(c)
    builds = dc.log_values(c, "demExternalForceTest", r"DEM lists: (\d+) builds")
    print("  %s: %s list builds" % (name, builds[-1] if builds else "?"))
    return end, dc.state(c, end), per


def free_flight(check):
    F, T, t = (1.5, 0.0, -1.0), (0.1, -0.2, 0.3), 2.0
    parts = [dict(x=(0.7, 1.5, 5.1), d=D, U=(0.2, 0.0, -0.1), omega=(1.0, 0.0, -2.0)),
             dict(x=(3.2, 3.0, 2.0), d=D, U=(-0.3, 0.0, 0.25), omega=(0.0, 0.5, 0.0)),
             dict(x=(5.6, 4.5, 0.4), d=D)]
    end, state, _ = flight_run("flight", parts, F, T, t)
    check.that(end == "2" and len(state) == 3, "ran to t = %s with %d spheres" % (end,
                                                                               len(state)))
    check_flight(check, "from a state", parts, state, F, T, t)

    # From rest, serial and on 2 ranks split in x
    rest = [dict(x=p["x"], d=p["d"]) for p in parts]
    serial = flight_run("flight-file-np1", rest, F, T, t, state=False)[1]
    check_flight(check, "from rest", rest, serial, F, T, t)
    end, split, per = flight_run("flight-file-np2", rest, F, T, t, ranks=2, state=False)
    check.that(end == "2" and split == serial and per[:2] == [1, 2] and per[2] == [3, 0],
               "2 ranks split in x: identical to serial; two spheres migrated (per "
               "processor %s at the start, %s at the end)" % (per[:2], per[2]))


def tracks(check):
    F, T, t = (1.5, 0.0, 0.0), (0.1, -0.2, 0.3), 2.0
    parts = [dict(x=(0.5 + 0.4 * k, 1.5 + 1.5 * (k % 3), 0.75 + 1.5 * (k // 3)), d=D)
             for k in range(12)]
    end, state, _ = flight_run("tracks", parts, F, T, t, state=False)
    check.that(end == "2" and len(state) == 12, "tracks: ran to t = %s with %d spheres"
               % (end, len(state)))
    check_flight(check, "tracks", parts, state, F, T, t)
    widest = dc.widest_kernel()
    print("  kicks exercised: the default run uses %s" % (
        "the AVX-512 kicks (eight particles at once)" if widest == "avx512" else
        "the scalar kicks (no AVX-512 here: the comparison below is scalar with scalar)"))
    scalar = flight_run("tracks-scalar", parts, F, T, t, state=False,
                        extra="vectorise no;")[1]
    check.that(scalar == state, "tracks: vectorise no gives the same bits as the default"
               " (%s kicks)" % ("AVX-512" if widest == "avx512" else "scalar"))


def resting(check):
    G, RHOF, Fy = 1.0, 1.0, 0.7
    W = (RHOP - RHOF) * math.pi / 6 * D ** 3 * G
    props = dc.properties("forceRange %r; kn %r; epsD 0.3; muC 0.4;" % (DC, KN),
                          rhoP=RHOP, rhoF=RHOF, g=(0, -G, 0), buoyancy="yes")
    c = dc.case("externalForce-resting", (4, 4, 4), (4.0, 4.0, 4.0), props, 1.0, 0.01)
    dc.write_state(c, [dict(x=(2.0, 0.5 * D + DC, 2.0), d=D)])
    fc.run(c, ["demExternalForceTest", "-force", vec((0, -Fy, 0))], "demExternalForceTest")
    p = dc.state(c, fc.latest_time(c))[0]
    overlap = DC - (p["x"][1] - 0.5 * D)
    expect = (W + Fy) / KN
    print("  resting: overlap %.10e, (W + F)/k_n %.10e, W/k_n %.10e"
          % (overlap, expect, W / KN))
    check.that(abs(overlap / expect - 1) < 1e-6,
               "resting under weight plus external force: overlap = (W + F)/k_n (%.1e)"
               % (overlap / expect - 1))


def main():
    check = fc.Check("externalForce")
    ok, log = build()
    if not ok:
        print(log)
    check.that(ok, "wmake %s" % os.path.relpath(DRIVER, fc.PROJECT))
    if ok:
        free_flight(check)
        tracks(check)
        resting(check)
    check.done()


if __name__ == "__main__":
    main()
