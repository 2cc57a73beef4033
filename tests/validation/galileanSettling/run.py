#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A free sphere settling in a uniform stream: Galilean invariance.

A sphere of TO1's Ga 28.37 and density ratio 2.5 settles from rest in a
triply periodic box of 5.4 x 16 x 5.4 D (zero net flux along gravity, -y)
whose fluid moves along x at U_x; the sphere takes up the stream's speed.
Its settling velocity relative to the fluid must not depend on U_x: the
reference is the same run at U_x = 0 (exact, whatever the box).  In TO1 the
particles cross the grid at about 1 u_b = 4.1 u_g.  Writes
tests/results/galilean-settling.json (rows merged by U_x, D/dx, virtual
mass, time step).

    python3 tests/validation/galileanSettling/run.py [--ux 0,1,4] [--resolution 5]
        [--virtual-mass 3] [--dtfactor 1] [--time 30] [--given] [--inner-fluid rigid]
        [--kernel roma3] [--passes 2] [--retraction 0.3] [--operators cartesian]
        [--convection fourthOrder] [--flux-interpolation linear]

The time step is 0.35 dx / (U_x + 0.7 u_g) times --dtfactor.  --given
separates the forcing and the fluid from the free sphere's equations: a
sphere of given motion in a cube of 5.4 D, held in a stream of 0.64 u_g
along x (its settling speed), against the same sphere moving at U_x along z
with the fluid (the stream (0.64, 0, U_x)): the drags (driving gradient
times volume, last quarter of 30 D/u_g) must agree.  --kernel, --passes,
--retraction, --operators, --convection (div(phi,U), generic operators) and
--flux-interpolation (interpolationSchemes flux(U), generic) set both runs of
--given; each row records them, and the collocation signatures of both runs'
last fields (checkerboard parts of p and u, the cell velocities' divergence).

The errors of the new rows with the default settings are checked against
BOUNDS (README; by given motion, U_x, D/dx and convection), the others only for a
finite figure: exit 1 outside a bound or when a run stopped.

--quick: the free sphere at U_x 4, D/dx 5, virtual mass 1 (or
--virtual-mass), 12 D/u_g, with the inner-fluid integral against the rigid
inner fluid (exact for a rigid interior; both share the forcing's error),
against QUICK_BOUND; cases in tests/work/quick-*, no results file.
"""
import argparse
import json
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

GA, RATIO = 28.37, 2.5
RESULT = os.path.join(HERE, "..", "..", "results", "galilean-settling.json")
# the inner-fluid integral's volume at a stage's end: moving with the sphere
# (the earlier rows: "fixed", the start's cells)
VOLUME = "moving"
# error against Galilean invariance, default settings, by (given motion,
# U_x, D/dx): free -6.6% (1, 5), -22.6% and -22.7% (4, 5; virtual mass 3
# and 1), -11.6% (4, 8); given motion +5.6% (1, 5), +31.7% (4, 5), +11.9% (4, 8)
BOUNDS = {(False, 1.0, 5, "Gauss linear"): (-0.09, -0.045),
          (False, 4.0, 5, "Gauss linear"): (-0.26, -0.19),
          (False, 4.0, 8, "Gauss linear"): (-0.14, -0.09),
          (True, 1.0, 5, "Gauss linear"): (0.04, 0.075),
          (True, 4.0, 5, "Gauss linear"): (0.29, 0.35),
          (True, 4.0, 8, "Gauss linear"): (0.10, 0.14),
          # fourthOrder: free, virtual mass 3: -1.54% (U_x 1, D/dx 5), -6.58%
          # (4, 5), -2.69% (4, 8); given motion at U_x 4: +5.3% (D/dx 5), +1.2% (8)
          (False, 1.0, 5, "fourthOrder"): (-0.03, 0.0),
          (False, 4.0, 5, "fourthOrder"): (-0.085, -0.045),
          (False, 4.0, 8, "fourthOrder"): (-0.045, -0.01),
          (True, 4.0, 5, "fourthOrder"): (0.04, 0.065),
          (True, 4.0, 8, "fourthOrder"): (0.005, 0.02)}
QUICK = dict(ux=4.0, resolution=5, virtualMass=1.0, time=12.0)
# quick, 12 D/u_g: integral against rigid +0.72% (still settling: +0.1% at 20 D/u_g;
# virtualMass 0: +0.15%; the fixed volume of the stage start gave -31% at 20), and
# against U_x 0 -19.2% (-22.7% at 30 D/u_g: the forcing's error at U_x dx/nu 23)
# With RK3 convection fourthOrder (the default; the figures above are linear's):
# against rigid +0.83% (virtualMass 0: +0.30%), against U_x 0 -5.05% (vm 0: -5.15%)
QUICK_BOUND = {"rigid": (0.005, 0.0095), "galilean": (-0.065, -0.035)}


def settle(Ux, res, vm, dtFactor, T, inner="integral", name="galileanSettling", quick=False):
    """The free sphere's run; its case is tests/work/<name>-<its settings>."""
    nu, g = 1.0 / GA, 1.0 / (RATIO - 1)
    n, L = cc.grid((5.4, 16.0, 5.4), res)
    h = L[0] / n[0]
    dt = 0.35 * h / max(1.0, abs(Ux) + 0.7) * dtFactor
    steps = 60 * int(math.ceil(T / dt / 60))
    case = cc.sphere_box(vd.quick_name("%s-%g-%d-vm%g-dt%g-%s-T%g"
                                       % (name, Ux, res, vm, dtFactor, inner, T), quick)
                         if quick else
                         "%s-%g-%d-vm%g-dt%g-%s" % (name, Ux, res, vm, dtFactor, inner),
                         n, L,
                         [(L[0] / 2, 0.75 * L[1], L[2] / 2, 1.0)], nu, RATIO, 1.0, (0, -g, 0),
                         steps, dt, steps // 60, driving=("flowRate", ((0, 1, 0), 0.0)),
                         U0="uniform (%r 0 0)" % Ux)
    fc.write(case, "constant/immersedBoundaryProperties",
             ic.ibm_dict(retraction=0.3) + "virtualMass %g; innerFluid %s;\n" % (vm, inner))
    wall = cc.run(case)
    V, Vp = L[0] * L[1] * L[2], cc.sphere_volume(1.0)
    rows = [(t, U[0], o[0]) for t, x, U, o in cc.history(case) if t > 0]
    last = [r for r in rows if r[0] > 0.75 * rows[-1][0]]
    mean = lambda k, c: sum(r[k][c] for r in last) / len(last)  # noqa: E731
    # relative to the fluid outside the sphere (zero net flux along y)
    vs = -mean(1, 1) * (1 + Vp / (V - Vp))
    return {"given motion": False, "U_x [u_g]": Ux, "D/dx": res, "virtual mass": vm,
            "inner fluid": inner, "inner-fluid volume": VOLUME if inner == "integral" else "-",
            "deltaT [D/u_g]": dt,
            "time-step factor": dtFactor, "cells": cc.cells(n), "steps": steps,
            "simulated time [D/u_g]": steps * dt, "wall time [s]": wall, "cores": 1,
            "settling velocity [u_g] (mean of the last quarter)": vs,
            "sphere's u_x [u_g]": mean(1, 0), "sphere's spin omega_z [u_g/D]": mean(2, 2),
            "case": case}


# The settings of the spatial discretisation a row of --given records (and
# the rows before them had)
SETTINGS = {"kernel": "roma3", "nPasses": 2, "retraction": 0.3, "operators": "cartesian",
            "convection": "fourthOrder", "flux interpolation": "linear"}
PROJECT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))


def relative(case):
    """A case's path relative to the repository (tests/work/...)."""
    i = case.find("tests/work/")
    return case[i:] if i >= 0 else os.path.relpath(case, PROJECT)


def nyquist(f, N):
    """The checkerboard (odd-even in x, y and z) part of a cell field on the
    N^3 periodic grid: d2x d2y d2z f / 64 with d2 = (1, -2, 1); a pure
    (-1)^(i+j+k) mode passes whole, a smooth field as O(h^6)."""
    def d2(g, s):
        out = [0.0] * len(g)
        for c in range(len(g)):
            i = (c // s) % N
            lo = c - s if i > 0 else c + (N - 1) * s
            hi = c + s if i < N - 1 else c - (N - 1) * s
            out[c] = g[lo] - 2 * g[c] + g[hi]
        return out
    return [v / 64 for v in d2(d2(d2(f, 1), N), N * N)]


def signatures(case, N, L, Urel):
    """Collocation signatures of the last written fields: the rms of the
    checkerboard part of p [rho Urel^2] and of u - <u> [Urel], and the rms
    and max of the cell velocities' central divergence [Urel/D] (the face
    fluxes are divergence-free; on a staggered grid the velocity is)."""
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    p = fc.read_internal(case, t, "p")
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))  # noqa: E731
    h = L / N
    cp = rms(nyquist(p, N)) / Urel ** 2
    cu = [rms(nyquist([u[m] for u in U], N)) / Urel for m in range(3)]
    div = []
    for c in range(N ** 3):
        i, j, k = c % N, (c // N) % N, c // (N * N)
        d = 0.0
        for m, (s, q) in enumerate(((1, i), (N, j), (N * N, k))):
            hi = c + s if q < N - 1 else c - (N - 1) * s
            lo = c - s if q > 0 else c + (N - 1) * s
            d += U[hi][m] - U[lo][m]
        div.append(d / (2 * h) / Urel)
    return {"checkerboard p, rms [rho U_rel^2]": cp,
            "checkerboard u - <u>, rms (x, y, z) [U_rel]": cu,
            "cell-velocity divergence, rms [U_rel/D]": rms(div),
            "cell-velocity divergence, max [U_rel/D]": max(abs(x) for x in div)}


def given(W, res, T, dtFactor=1.0, name="galileanGiven", moving=None, **settings):
    """The drag of a sphere of given motion at rest in the stream (0.64 0 0)
    and moving at (0 0 W) in the stream (0.64 0 W), with the settings of
    SETTINGS (the forcing and the stage operators) changed by settings, and
    of the moving run by moving as well (a pair that differs on purpose:
    the tests' deliberately wrong input); the cases are
    tests/work/<name>-<the settings>-fixed and -moving."""
    st = dict(SETTINGS, **settings)
    # the cartesian path has Gauss linear, Gauss cubic and fourthOrder (RK3
    # convection cubic, fourthOrder); fourthOrder only the cartesian path
    cartesian = {"Gauss linear": "linear", "Gauss cubic": "cubic", "fourthOrder": "fourthOrder"}
    if st["operators"] == "cartesian" and (st["convection"] not in cartesian
                                           or st["flux interpolation"] != "linear"):
        sys.exit("--convection other than Gauss linear, Gauss cubic or fourthOrder, and "
                 "--flux-interpolation, need --operators generic")
    if st["operators"] == "generic" and st["convection"] == "fourthOrder":
        sys.exit("--convection fourthOrder needs --operators cartesian")
    Ub, nu, L = 0.64, 1.0 / GA, 5.4
    N = int(round(L * res))
    dt = 0.35 * (L / N) / (W + Ub + 0.1) * dtFactor
    steps = int(T / dt)
    tag = "-".join(str(st[k]) for k in SETTINGS if st[k] != SETTINGS[k]).replace(" ", "")
    tag = tag.replace("(", "").replace(")", "")
    drag, wall, sig = {}, {}, {}
    for run, motion, w in (("fixed", "holdAll yes;", 0.0),
                           ("moving", "prescribedMotion { U (0 0 %r); omega (0 0 0); }" % W, W)):
        forcing = dict(st, **(moving or {})) if run == "moving" else st
        case = ic.sphere_case("%s-%g-%d-dt%g%s-%s" % (name, W, res, dtFactor,
                                                      "-" + tag if tag else "", run),
                              (N, N, N), (L, L, L),
                              [(L / 2, L / 2, L / 2, 1.0)], nu, Ub, steps * dt, dt,
                              ibm=ic.ibm_dict(kernel=forcing["kernel"],
                                              nPasses=forcing["nPasses"],
                                              retraction=forcing["retraction"]),
                              motion=motion, operators=st["operators"],
                              writeInterval=steps * dt, U0="uniform (%r 0 %r)" % (Ub, w))
        if st["operators"] == "cartesian":
            fv = os.path.join(case, "system", "fvSolution")
            text = open(fv).read()
            open(fv, "w").write(text.replace(
                "operators cartesian;",
                "operators cartesian; convection %s;" % cartesian[st["convection"]]))
        if st["operators"] == "generic":
            fc.write(case, "system/fvSchemes", fc.FV_SCHEMES.replace(
                "div(phi,U) Gauss linear;", "div(phi,U) %s;" % st["convection"]).replace(
                "default linear;", "default linear; flux(U) %s;" % st["flux interpolation"]))
        start = time.time()
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
        wall[run] = time.time() - start
        g = [float(l.split()[1]) for l in open(os.path.join(
            case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
        tail = g[-len(g) // 4:]
        drag[run] = sum(tail) / len(tail) * L ** 3
        sig[run] = signatures(case, N, L, Ub)
    row = {"given motion": True, "U_x [u_g]": W, "D/dx": res, "virtual mass": None,
           "inner fluid": "integral", "inner-fluid volume": "-"}
    row.update(st)
    row.update({
        "time-step factor": dtFactor, "deltaT [D/u_g]": dt, "cells": N ** 3, "steps": 2 * steps,
        "wall time [s]": wall["fixed"] + wall["moving"],
        "wall time, held / moving [s]": [wall["fixed"], wall["moving"]], "cores": 1,
        "drag, held [rho u_g^2 D^2]": drag["fixed"],
        "drag, moving with the stream [rho u_g^2 D^2]": drag["moving"],
        "error": drag["moving"] / drag["fixed"] - 1,
        "signatures, held": sig["fixed"], "signatures, moving": sig["moving"],
        "case": relative(case)})
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ux", default="0,1,4")
    ap.add_argument("--resolution", type=int, default=5)
    ap.add_argument("--virtual-mass", type=float, default=None,
                    help="of the free sphere (default 3; --quick: 1)")
    ap.add_argument("--dtfactor", type=float, default=1.0)
    ap.add_argument("--time", type=float, default=30.0)
    ap.add_argument("--given", action="store_true", help="a sphere of given motion (above)")
    ap.add_argument("--inner-fluid", default="integral", choices=("integral", "rigid"),
                    help="immersedBoundaryProperties innerFluid of the free sphere")
    ap.add_argument("--kernel", default="roma3", choices=("roma3", "peskin4"),
                    help="--given: immersedBoundaryProperties kernel")
    ap.add_argument("--passes", type=int, default=2, help="--given: nPasses")
    ap.add_argument("--retraction", type=float, default=0.3, help="--given: retraction")
    ap.add_argument("--operators", default="cartesian", choices=("cartesian", "generic"),
                    help="--given: fvSolution RK3 operators")
    ap.add_argument("--convection", default="fourthOrder",
                    help="--given: fvSchemes div(phi,U) (generic operators); with the "
                         "cartesian ones Gauss linear, Gauss cubic or fourthOrder (RK3 "
                         "convection cubic, fourthOrder)")
    ap.add_argument("--flux-interpolation", default="linear",
                    help="--given, generic operators: interpolationSchemes flux(U), the "
                         "face flux of u* that the projection corrects")
    ap.add_argument("--quick", action="store_true",
                    help="free sphere at U_x 4, D/dx 5, 12 D/u_g: the inner-fluid integral "
                         "against the rigid inner fluid; no results file")
    a = ap.parse_args()
    if a.quick:
        quick(QUICK["virtualMass"] if a.virtual_mass is None else a.virtual_mass)
    a.virtual_mass = 3.0 if a.virtual_mass is None else a.virtual_mass
    load = os.getloadavg()
    if a.given:
        runs = [given(float(u), a.resolution, a.time, a.dtfactor, kernel=a.kernel,
                      nPasses=a.passes, retraction=a.retraction, operators=a.operators,
                      convection=a.convection, **{"flux interpolation": a.flux_interpolation})
                for u in a.ux.split(",") if float(u) != 0]
    else:
        runs = [settle(float(u), a.resolution, a.virtual_mass, a.dtfactor, a.time, a.inner_fluid)
                for u in a.ux.split(",")]
    for r in runs:
        for k, v in SETTINGS.items():
            r.setdefault(k, v)
        r["case"] = relative(r["case"])
    new = list(runs)
    key = ("given motion", "U_x [u_g]", "D/dx", "virtual mass", "time-step factor",
           "inner fluid", "inner-fluid volume") + tuple(SETTINGS)
    old = json.load(open(RESULT))["runs"] if os.path.exists(RESULT) else []
    for r in old:
        # the rows before the settings were options had the defaults
        for k, v in SETTINGS.items():
            r.setdefault(k, v)
        r["case"] = relative(r["case"])
    runs = [r for r in old if not any(all(r.get(k) == n.get(k) for k in key)
                                      for n in runs)] + runs
    for r in runs:
        if r["given motion"]:
            print("given motion, U_x %g, D/dx %d, dt x %g, %s: drag held %.4f, moving %.4f, "
                  "error %+.2f%%, %.0f s" % (
                      r["U_x [u_g]"], r["D/dx"], r["time-step factor"],
                      ", ".join("%s %s" % (k, r[k]) for k in SETTINGS),
                      r["drag, held [rho u_g^2 D^2]"],
                      r["drag, moving with the stream [rho u_g^2 D^2]"], 100 * r["error"],
                      r["wall time [s]"]))
            continue
        ref = [q for q in runs if q["U_x [u_g]"] == 0 and q["D/dx"] == r["D/dx"]
               and not q["given motion"] and q["inner fluid"] == r["inner fluid"]
               and q["inner-fluid volume"] == r["inner-fluid volume"]
               and q["virtual mass"] == r["virtual mass"]
               and q["time-step factor"] == r["time-step factor"]
               and all(q[k] == r[k] for k in SETTINGS)]
        if ref:
            r["reference (U_x = 0, same D/dx and virtual mass) [u_g]"] = \
                ref[0]["settling velocity [u_g] (mean of the last quarter)"]
            r["error"] = (r["settling velocity [u_g] (mean of the last quarter)"]
                          / r["reference (U_x = 0, same D/dx and virtual mass) [u_g]"] - 1)
        print("U_x %g, D/dx %d, virtual mass %g, inner fluid %s (volume %s), dt x %g: settling "
              "%.4f u_g, error %s, u_x %.4f, omega_z %+.3f" % (
                  r["U_x [u_g]"], r["D/dx"], r["virtual mass"], r["inner fluid"],
                  r["inner-fluid volume"],
                  r["time-step factor"],
                  r["settling velocity [u_g] (mean of the last quarter)"],
                  "%+.1f%%" % (100 * r["error"]) if "error" in r else "-",
                  r["sphere's u_x [u_g]"], r["sphere's spin omega_z [u_g/D]"]), flush=True)
    check = vd.Bounds("Galilean settling")
    for r in new:
        label = "%s, U_x %g, D/dx %d: error against Galilean invariance" % (
            "given motion" if r["given motion"] else "free, virtual mass %g" % r["virtual mass"],
            r["U_x [u_g]"], r["D/dx"])
        figure = r.get("error", r.get("settling velocity [u_g] (mean of the last quarter)"))
        k = (r["given motion"], r["U_x [u_g]"], r["D/dx"], r["convection"])
        if k in BOUNDS and r["time-step factor"] == 1.0 and r["inner fluid"] == "integral" \
                and all(r[s] == v for s, v in SETTINGS.items() if s != "convection") \
                and "error" in r:
            check.within(label, figure, *BOUNDS[k])
        else:
            check.within(label + " (no bound for this setting: finite)", figure,
                         -float("inf"), float("inf"))
    benchutil.write_json(RESULT, {
        "name": "galilean-settling",
        "what": "free sphere (Ga 28.37, density ratio 2.5: TO1's) settling from rest in a "
                "triply periodic 5.4 x 16 x 5.4 D box, zero net flux along gravity, the fluid "
                "moving along x at U_x; mode coupled, roma3, nPasses 2, retraction 0.3, "
                "cartesian operators; rows with 'given motion': a sphere of given motion in a "
                "5.4 D cube, held in a stream of 0.64 u_g along x, against moving at U_x along "
                "z with the fluid, each row with its kernel, nPasses, retraction, operators, "
                "convection (fvSchemes div(phi,U)) and flux interpolation (flux(U))",
        "reference": "Galilean invariance: the settling velocity at U_x = 0 (same D/dx, "
                     "virtual mass), or the held sphere's drag (given motion), exact",
        "command (last invocation)": " ".join(["python3"] + sys.argv),
        "machine": benchutil.machine(load),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "runs": sorted(runs, key=lambda r: (r["given motion"], r["D/dx"],
                                            r["virtual mass"] or 0, r["time-step factor"],
                                            r["U_x [u_g]"],
                                            tuple(str(r[k]) for k in SETTINGS)))})
    print("wrote", os.path.normpath(RESULT))
    check.done()


def quick(vm):
    """The quick mode: exits."""
    v = {}
    for ux, inner in ((QUICK["ux"], "rigid"), (QUICK["ux"], "integral"), (0.0, "integral")):
        r = settle(ux, QUICK["resolution"], vm, 1.0, QUICK["time"], inner, quick=True)
        v[ux, inner] = r["settling velocity [u_g] (mean of the last quarter)"]
        print("U_x %g, inner fluid %s: settling velocity %.4f u_g, u_x %.3f u_g, %.0f s"
              % (ux, inner, v[ux, inner], r["sphere's u_x [u_g]"], r["wall time [s]"]),
              flush=True)
    check = vd.Bounds("Galilean settling (quick)")
    label = "U_x %g, D/dx %d, virtual mass %g, %g D/u_g: " % (
        QUICK["ux"], QUICK["resolution"], vm, QUICK["time"])
    check.within(label + "settling velocity, inner-fluid integral against rigid inner fluid - 1",
                 v[QUICK["ux"], "integral"] / v[QUICK["ux"], "rigid"] - 1, *QUICK_BOUND["rigid"])
    check.within(label + "settling velocity against U_x 0 - 1 (Galilean invariance)",
                 v[QUICK["ux"], "integral"] / v[0.0, "integral"] - 1, *QUICK_BOUND["galilean"])
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
