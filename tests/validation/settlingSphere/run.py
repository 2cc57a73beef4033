#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A heavy sphere settling, Uhlmann & Dusek (2014): Ga = 144,
rho_p/rho_f = 1.5, terminal Re = 185.08.  Triply periodic box of
5.34 D x L x 5.34 D with gravity along -y; the flow rate along y is held
(constantFlowRate), so a mean pressure gradient carries the net weight.
With the fringe (default) the fluid flows up at 1.285 u_g and Re is
relative to it; without (--nofringe) the net flux is zero and Re is
relative to the mean of the fluid outside the sphere.  --held: the sphere
held in the inflow, its drag against its net weight.  Writes
tests/results/settling-sphere.json (merging the rows of earlier
invocations; README.md lists the commands).

    python3 tests/validation/settlingSphere/run.py [--resolution 8,12] [--length 16]
        [--time 30] [--retraction 0.5] [--passes 2] [--release 8] [--extend] [--held]
        [--ga 28.37 --ratio 2.5] [--virtual-mass 3]

--ga and --ratio other than the reference's (with --nofringe: the inflow is
the reference's settling speed) give a resolution study without a published
reference (TO1's Ga 28.37 and density ratio 2.5 at D/dx 5, 8, 10); their
rows carry no error.

Each run of the reference's setting (Ga 144, ratio 1.5, the fringe, L = 16 D,
the 5.34 D box, D/dx 8 or finer, 2 passes, retraction 0.3 or 0.5, the
default time step and virtual mass; the convection linear, or fourthOrder
with retraction 0.3) is checked against BOUNDS (README): Re
free, the drag held; every run must finish with a finite figure.  Exit 1
outside a bound.

--quick: D/dx 6, retraction 0.5, held in the inflow until 6 D/u_g, then free
to 16 D/u_g (under a minute of one core), Re against QUICK_BOUND; cases in
tests/work/quick-*, no results file.
"""
import argparse
import json
import math
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402
from testlib import benchutil  # noqa: E402
from testlib import validation as vd  # noqa: E402

GA, RATIO, RE_REF = 144.0, 1.5, 185.08
U_IN = 1.285                             # their settling velocity [u_g], large box
RESULT = os.path.join(HERE, "..", "..", "results", "settling-sphere.json")
# Re/185.08 - 1 (free) and drag/net weight - 1 (held) of the reference's
# setting at D/dx >= 8, by retraction: free r 0.5 +1.25%, +1.36% (8), +0.66%
# (12), -0.41% (16); r 0.3 -4.21%, -3.07%, -2.97%; held r 0.5 -1.76%,
# -0.63%, +0.62%, +2.04% (20, 8.4 D/u_g); r 0.3 +6.85%, +4.91%, +4.84%;
# with RK3 convection fourthOrder, free r 0.3 -1.19% (8), -0.97% (12)
BOUNDS = {("free", 0.5, "linear"): (-0.015, 0.02), ("free", 0.3, "linear"): (-0.05, -0.02),
          ("held", 0.5, "linear"): (-0.025, 0.03), ("held", 0.3, "linear"): (0.035, 0.08),
          ("free", 0.3, "fourthOrder"): (-0.02, 0.0)}
# quick (RK3 convection fourthOrder): +1.54% (virtualMass 0: +1.60%; convection
# linear: -1.21%)
QUICK = dict(resolution=6, retraction=0.5, release=6.0, time=16.0)
QUICK_BOUND = (0.0151, 0.0157)


def settle(resolution, length, T, ratio=RATIO, Ga=GA, width=5.34, fringe=True,
           name="settlingSphere", writes=40, mode="coupled", reuse=False,
           retraction=0.3, passes=2, release=None, extend=False, dtFactor=1.0,
           virtualMass=None, convection="fourthOrder"):
    """Units D = 1, u_g = 1, rho_f = 1.  With the fringe: the fluid flows up
    at U_IN, driven back to that uniform stream in the last quarter of the
    box (src/fluid/fringeRegion; Uhlmann & Dusek's inflow at the estimated
    settling speed), the sphere starts at rest 4 D above the box's bottom;
    without: zero net flux, the sphere meets its own wake every L.
    retraction, passes: the forcing's (constant/immersedBoundaryProperties;
    the defaults 0.3 and 2 keep the case names of the first runs).
    release: held (mode fixedBed) in the inflow until then, then free: it
    starts near its terminal state and its wake is formed.  extend: run a
    finished case on to T (from its last time, at its write interval).  reuse:
    read a finished run of the same case instead of running it again.
    Returns the run's record and its Re(t) series."""
    nu = 1.0 / Ga
    g = 1.0 / abs(ratio - 1)             # u_g^2 = |ratio - 1| g D
    n, L = cc.grid((width, length, width), resolution)
    h = L[0] / n[0]
    dt = 0.35 * h * dtFactor             # Courant number 0.45 at |u| = 1.3 u_g
    steps = writes * int(math.ceil(T / dt / writes))
    Uin = math.copysign(U_IN, ratio - 1) if fringe else 0.0
    forcing = "" if (retraction, passes) == (0.3, 2) else "-r%g-p%d" % (retraction, passes)
    forcing += "-released%g" % release if release else ""
    forcing += "" if width == 5.34 else "-w%g" % width
    forcing += "" if dtFactor == 1.0 else "-dt%g" % dtFactor
    forcing += "" if Ga == GA else "-Ga%g" % Ga
    forcing += "" if virtualMass is None else "-vm%g" % virtualMass
    forcing += "" if convection == "linear" else "-" + convection
    case_name = "%s-%d-%g-%g%s-%s%s" % (name, resolution, length, ratio,
                                        "-fringe" if fringe else "", mode, forcing)
    case = os.path.join(fc.WORK, case_name)
    wall = cc.finished_wall_time(case) if reuse else None
    if extend:
        every = int(re.search(r"writeInterval ([0-9]+);",
                              open(os.path.join(case, "system", "controlDict")).read()).group(1))
        steps = every * int(math.ceil(T / dt / every))
        set_end_time(case, steps * dt)
        wall = earlier_wall_time(case) + cc.run(case)
        cc.prune_fields(case)
    elif wall is None:
        cc.sphere_box(case_name, n, L,
                      [(L[0] / 2, L[1] / 4 if Uin > 0 else 0.75 * L[1], L[2] / 2, 1.0)],
                      nu, ratio, 1.0, (0, -g, 0), steps, dt, steps // writes,
                      driving=("flowRate", ((0, 1, 0), Uin)),
                      mode="fixedBed" if release else mode,
                      U0="uniform (0 %r 0)" % Uin)
        fc.write(case, "constant/immersedBoundaryProperties",
                 ic.ibm_dict(nPasses=passes, retraction=retraction)
                 + ("" if virtualMass is None else "virtualMass %g;\n" % virtualMass))
        ic.set_convection(case, convection)
        if fringe:
            start = 0.75 * L[1] if Uin > 0 else 0.0
            fc.write(case, "constant/fringeProperties",
                     "active yes; direction 1; start %r; length %r; rampLength %r; U (0 %r 0);\n"
                     % (start, 0.25 * L[1], 0.08 * L[1], Uin))
        wall = 0.0
        if release:
            held = (steps // writes) * int(round(release / dt / (steps // writes)))
            set_end_time(case, held * dt)
            wall = cc.run(case)
            set_end_time(case, steps * dt)
            fc.write(case, "constant/couplingProperties", "mode %s;\n" % mode)
        wall += cc.run(case)
        cc.prune_fields(case)
    V = L[0] * L[1] * L[2]
    Vp = cc.sphere_volume(1.0)
    rows = []
    for t, x, U, omega in cc.history(case):
        if t > 0:
            # the reference fluid velocity: the inflow (fringe), or the mean of
            # the fluid outside the sphere, -Vp v_p/(V - Vp) at zero net flux
            uf = [0, Uin, 0] if fringe else [-u * Vp / (V - Vp) for u in U[0]]
            vrel = [u - f for u, f in zip(U[0], uf)]
            rows.append((t, math.sqrt(sum(c * c for c in vrel)) / nu, U[0], x[0]))
    Re, spread = cc.steady_value([r[1] for r in rows])
    F = ic.read_cloud_field(case, fc.latest_time(case), "hydroForce")[0]
    lateral = max(math.hypot(r[3][0] - L[0] / 2, r[3][2] - L[2] / 2) for r in rows)
    sideways = lateral_speed(rows)
    record = {"D/dx": resolution, "box / D": [L[0], L[1], L[2]], "fringe": fringe,
              "retraction [dx]": retraction, "nPasses": passes,
              "start": start_label(mode, release), "inflow [u_g]": Uin, "cells": cc.cells(n),
              "steps": steps, "deltaT [D/u_g]": dt, "simulated time [D/u_g]": steps * dt,
              "wall time [s]": wall, "cores": 1, "density ratio": ratio, "Ga": Ga, "mode": mode,
              "virtual mass": 1 if virtualMass is None else virtualMass,
              "convection": convection,
              "terminal Re (mean of the last quarter)": Re,
              "spread of Re over the last quarter": spread,
              "settling velocity [u_g]": Re * nu,
              "largest lateral drift [D]": lateral,
              "largest lateral speed [u_g]": sideways[0],
              "lateral speed at the end [u_g]": sideways[1],
              "hydrodynamic force against the net weight at the end": F[1] / ((ratio - 1) * g * Vp),
              "vertical travel [D]": travel(rows), "case": os.path.relpath(case, fc.PROJECT)}
    return record, [(r[0], r[1]) for r in rows]


def earlier_wall_time(case):
    """The wall time of the run of case recorded in the results file; for a
    run stopped before it was recorded, from its mesh to its last write
    (the file times)."""
    rows = [r for r in json.load(open(RESULT))["runs"] if r["case"] == os.path.relpath(case, fc.PROJECT)]
    if rows:
        return max(rows, key=lambda r: r["simulated time [D/u_g]"])["wall time [s]"]
    last = cc.written_times(case)[-1][1]
    return (os.path.getmtime(os.path.join(case, last, "lagrangian", "particles", "U"))
            - os.path.getmtime(os.path.join(case, "log.blockMesh")))


def lateral_speed(rows):
    """Largest and last speed of the sphere across gravity (x, z)."""
    speeds = [math.hypot(r[2][0], r[2][2]) for r in rows]
    return max(speeds), speeds[-1]


def start_label(mode, release):
    if mode == "fixedBed":
        return "held"
    return "held until %g D/u_g" % release if release else "rest"


def set_end_time(case, end):
    path = os.path.join(case, "system", "controlDict")
    text, n = re.subn(r"endTime [^;]*;", "endTime %r;" % end, open(path).read(), count=1)
    assert n == 1, path
    open(path, "w").write(text)


def travel(rows):
    """Distance along y from the first to the last write, integrated from the
    velocities (the positions wrap around the periodic box)."""
    return sum((b[0] - a[0]) * (a[2][1] + b[2][1]) / 2 for a, b in zip(rows, rows[1:]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--resolution", default="8,12")
    ap.add_argument("--length", default="16")
    ap.add_argument("--width", type=float, default=5.34,
                    help="lateral size of the box [D] (the reference's 5.34)")
    ap.add_argument("--nofringe", action="store_true", help="zero net flux, no inflow")
    ap.add_argument("--time", type=float, default=30.0)
    ap.add_argument("--extend", action="store_true",
                    help="run finished cases on to --time (their JSON rows are replaced)")
    ap.add_argument("--reuse", action="store_true", help="read finished runs, do not repeat them")
    ap.add_argument("--retraction", type=float, default=0.3, help="markers at R - r_d dx")
    ap.add_argument("--passes", type=int, default=2, help="forcing passes per stage")
    ap.add_argument("--dtfactor", type=float, default=1.0,
                    help="time step as a multiple of 0.35 dx/u_g")
    ap.add_argument("--release", type=float, default=None,
                    help="hold the sphere in the inflow until then [D/u_g], then release it")
    ap.add_argument("--ga", type=float, default=GA, help="Galileo number (the reference's 144)")
    ap.add_argument("--ratio", type=float, default=RATIO,
                    help="density ratio (the reference's 1.5)")
    ap.add_argument("--virtual-mass", type=float, default=None,
                    help="immersedBoundaryProperties virtualMass (the library's default 1)")
    ap.add_argument("--convection", choices=("linear", "cubic", "fourthOrder"),
                    default="fourthOrder", help="fvSolution RK3 convection (the default fourthOrder)")
    ap.add_argument("--held", action="store_true",
                    help="mode fixedBed: the sphere held in the inflow at the reference velocity")
    ap.add_argument("--quick", action="store_true",
                    help="D/dx 6, retraction 0.5, held until 6, free to 16 D/u_g; no results file")
    a = ap.parse_args()
    if a.quick:
        quick(a)
    reference = (a.ga, a.ratio) == (GA, RATIO)
    if not reference and not a.nofringe:
        sys.exit("run.py: --ga and --ratio other than 144 and 1.5 need --nofringe "
                 "(the fringe's inflow is the reference's settling speed)")
    if a.virtual_mass is not None and not 0 <= a.virtual_mass <= 4:
        sys.exit("run.py: --virtual-mass must lie in [0, 4] (immersedBoundaryProperties virtualMass)")
    load = os.getloadavg()
    runs = []
    check = vd.Bounds("settling sphere")
    for length in [float(x) for x in a.length.split(",")]:
        for res in [int(x) for x in a.resolution.split(",")]:
            rec, series = settle(res, length, a.time, width=a.width, fringe=not a.nofringe,
                                 mode="fixedBed" if a.held else "coupled", reuse=a.reuse,
                                 retraction=a.retraction, passes=a.passes,
                                 release=a.release, extend=a.extend, dtFactor=a.dtfactor,
                                 ratio=a.ratio, Ga=a.ga, virtualMass=a.virtual_mass,
                                 convection=a.convection)
            rec["command"] = " ".join(["python3"] + sys.argv)
            rec["date"] = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
            rec["commit"] = benchutil.git_commit()
            if a.held:
                # Re is the inflow's: the figure is the drag at that velocity
                for k in ("terminal Re (mean of the last quarter)", "settling velocity [u_g]",
                          "spread of Re over the last quarter"):
                    del rec[k]
                rec["relative error of the drag at the reference velocity"] = \
                    rec["hydrodynamic force against the net weight at the end"] - 1
            else:
                if reference:
                    rec["relative error"] = rec["terminal Re (mean of the last quarter)"] / RE_REF - 1
                rec["Re against time"] = series
            runs.append(rec)
            print(res, length, {k: v for k, v in rec.items() if k != "Re against time"},
                  flush=True)
            bound_run(check, rec, reference and length == 16 and a.width == 5.34
                      and a.dtfactor == 1.0 and a.virtual_mass is None and a.passes == 2)
    new = runs
    runs = cc.merged_runs(RESULT, runs, ("D/dx", "box / D", "fringe", "mode",
                                             "retraction [dx]", "nPasses", "start",
                                             "simulated time [D/u_g]", "deltaT [D/u_g]", "Ga",
                                             "density ratio", "virtual mass", "convection"),
                          defaults={"convection": "linear"})
    # an extended case replaces its shorter rows
    runs = [r for r in runs if r in new or r["case"] not in [n["case"] for n in new]]
    out = {"name": "settling-sphere",
           "what": "sphere released at rest in a triply periodic box, gravity along -y; the flow "
                   "rate along y held (the net weight carried by a mean pressure gradient): "
                   "with the fringe, an upward inflow at 1.285 u_g driven back to uniform in "
                   "the last quarter of the box; without, zero net flux. Re from the sphere's "
                   "velocity relative to the inflow (or to the mean of the fluid outside it), "
                   "mean of the last quarter of the run. mode fixedBed: the sphere held in "
                   "the inflow, its drag against its net weight",
           "reference": "Uhlmann & Dusek (2014), Ga = 144, rho_p/rho_f = 1.5: Re = 185.08 "
                        "(Int. J. Multiphase Flow 59; their box 5.34 D x 5.34 D x 16 D with inflow)",
           "command (last invocation)": " ".join(["python3"] + sys.argv),
           "settings": "kernel roma3, nPasses and retraction as in each run (the first runs: "
                       "the defaults 2 and 0.3 dx), explicit viscous terms, cartesian "
                       "operators, FFT solves, dt = 0.35 dx/u_g",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "runs": sorted(runs, key=lambda r: (r.get("Ga", GA) != GA, r.get("Ga", GA),
                                               r.get("virtual mass", 1), r["mode"],
                                               not r["fringe"], r["box / D"][1],
                                                      r["retraction [dx]"], r["nPasses"],
                                                      r["D/dx"], r["simulated time [D/u_g]"]))}
    benchutil.write_json(RESULT, out)
    print("wrote", os.path.normpath(RESULT))
    check.done()


def bound_run(check, rec, reference):
    """The run's figure against its bound (the reference's setting), or
    only finite and without blow-up."""
    held = rec["mode"] == "fixedBed"
    what = "drag/net weight - 1 (held)" if held else "Re/185.08 - 1"
    value = rec.get("relative error of the drag at the reference velocity" if held
                    else "relative error", rec.get("terminal Re (mean of the last quarter)"))
    label = "%s, D/dx %d, retraction %g%s" % (
        what, rec["D/dx"], rec["retraction [dx]"],
        "" if rec.get("convection", "linear") == "linear" else ", " + rec["convection"])
    check.that(not cc.blew_up(os.path.join(fc.PROJECT, rec["case"])),
               "D/dx %d: no nan or inf in the log" % rec["D/dx"])
    key = ("held" if held else "free", rec["retraction [dx]"], rec.get("convection", "linear"))
    if reference and rec["D/dx"] >= 8 and key in BOUNDS:
        check.within(label, value, *BOUNDS[key])
    else:
        check.within(label + " (no bound for this setting: finite)", value,
                     -float("inf"), float("inf"))


def quick(a):
    """The quick mode: exits."""
    rec, series = settle(QUICK["resolution"], 16, QUICK["time"], name="quick-settlingSphere",
                         retraction=QUICK["retraction"], release=QUICK["release"])
    err = rec["terminal Re (mean of the last quarter)"] / RE_REF - 1
    print("D/dx %d: Re %.2f (%+.2f%% from %.2f), spread %.1e, lateral drift %.2g D, %.0f s"
          % (rec["D/dx"], rec["terminal Re (mean of the last quarter)"], 100 * err, RE_REF,
             rec["spread of Re over the last quarter"], rec["largest lateral drift [D]"],
             rec["wall time [s]"]), flush=True)
    check = vd.Bounds("settling sphere (quick)")
    check.that(not cc.blew_up(os.path.join(fc.PROJECT, rec["case"])), "no nan or inf in the log")
    check.within("Re/185.08 - 1, D/dx %d, retraction %g, released at %g D/u_g"
                 % (QUICK["resolution"], QUICK["retraction"], QUICK["release"]), err,
                 *QUICK_BOUND)
    check.done()


if __name__ == "__main__":
    vd.guarded(main)
