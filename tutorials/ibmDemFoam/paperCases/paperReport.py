# SPDX-License-Identifier: GPL-3.0-or-later
"""The figures of a paper case's run (paperCase report): the bed, the
particle flux against the laminar fit (Kidanemariam & Uhlmann 2014, IJMF)
or Wong & Parker (2006) at the run's Shields number, the bed's change."""
import glob
import json
import math
import os
import platform
import re
import subprocess
import time


def series(name, file):
    rows = []
    for d in sorted(glob.glob(os.path.join("postProcessing", name, "*")),
                    key=lambda p: float(os.path.basename(p))):
        path = os.path.join(d, file + ".dat")
        if os.path.exists(path):
            rows += [[float(v) for v in l.split()] for l in open(path) if l.strip() and l[0] != "#"]
    return rows


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def log_floats(path, pattern):
    if not os.path.exists(path):
        return []
    return [float(m) for m in re.findall(pattern, open(path).read())]


def cpu():
    model, flags = "", []
    for l in open("/proc/cpuinfo"):
        if l.startswith("model name") and not model:
            model = l.split(":", 1)[1].strip()
        if l.startswith("flags") and not flags:
            flags = [f for f in l.split(":", 1)[1].split()
                     if f.startswith(("sse4", "avx", "fma"))]
    return model, flags


def run_cost(log):
    """(CPU s, wall s, steps) of a log appended over restarts: the last
    ExecutionTime and ClockTime of each segment."""
    if not os.path.exists(log):
        return 0.0, 0.0, 0
    text = open(log).read()
    cpu_s = wall = 0.0
    for seg in text.split("Starting time loop")[1:]:
        t = re.findall(r"ExecutionTime = (\S+) s  ClockTime = (\S+) s", seg)
        if t:
            cpu_s += float(t[-1][0])
            wall += float(t[-1][1])
    return cpu_s, wall, len(re.findall(r"(?m)^Courant number max", text))


def full_step(c):
    """The step the time-step bounds give: Courant 0.5 on max(|u|+|v|+|w|)
    (1.5 u_b laminar, about 1.4 turbulent) or diffusion number 0.5."""
    return min(0.5 * c.h / (1.5 if c.closed else 1.4), 0.5 * c.h ** 2 / (3 * c.nu))


def report(c, results):
    import paperCase as pc  # noqa: E402
    flux = series("flux", "flux")            # time mean min max
    flow = series("flow", "flowParameters")  # time h_b h_f u_b Re_b u_tau Re_tau Theta Ga H/D
    bed = series("bed", "bedHeight")         # time mean min max rms lambda_av
    t0 = c.spinUp
    tEnd = max(r[0] for r in flux) if flux else 0
    tAv = t0 + 0.5 * (tEnd - t0)              # averages over the second half of the run
    late = lambda rows: [r for r in rows if r[0] >= tAv - 1e-9]
    qp = mean([r[1] for r in late(flux)])
    Theta = mean([r[7] for r in late(flow)])
    Ga = mean([r[8] for r in late(flow)])
    qv = Ga ** 2 * c.nu
    ug = Ga * c.nu
    # No transport at Theta <= 0 (a bed shear stress against the flow); nan
    # stays nan
    if c.closed:
        ref = 1.66 * Theta ** 3.08 if not Theta <= 0 else 0.0
        refName = "1.66 Theta^3.08 (laminar fit, Kidanemariam & Uhlmann 2014, IJMF)"
        ours = qp / qv
        unit = "q_v = Ga^2 nu"
    else:
        ref = 4.93 * (Theta - 0.047) ** 1.6 if not Theta <= 0.047 else 0.0
        refName = "4.93 (Theta - 0.047)^1.6 (Wong & Parker 2006)"
        ours = qp / ug
        unit = "q_i = u_g D"
    x0 = dict(zip(pc.cloud_field("0/lagrangian/particles/id"),
                  pc.cloud_field("0/lagrangian/particles/centre")))
    tl = sorted((d for d in os.listdir(".") if re.match(r"^[0-9.eE+-]+$", d)), key=float)[-1]
    ids = pc.cloud_field(os.path.join(tl, "lagrangian", "particles", "id"))
    xs = pc.cloud_field(os.path.join(tl, "lagrangian", "particles", "centre"))
    Lx = c.L[0]   # displacements modulo the periodic length, in [-Lx/2, Lx/2)
    moved = [(x[0] - x0[i][0] + Lx / 2) % Lx - Lx / 2 for i, x in zip(ids, xs)]
    # sum V_i dx_i = Lx Lz int <q_p> dt: the mean displacement whatever the wraps
    swept = sum(0.5 * (a[1] + b[1]) * (b[0] - a[0]) for a, b in zip(flux, flux[1:]))
    meanFromFlux = swept * c.L[0] * c.L[2] / sum(math.pi / 6 * d ** 3 for d in pc.cloud_field(
        os.path.join(tl, "lagrangian", "particles", "d")))
    hb0 = bed[0][1] if bed else float("nan")
    log = "log.ibmDemFoam-coupled"
    resid = log_floats(log, r"residual \|U_d - U\| max (\S+)")
    ubs = [r[3] for r in flow]
    cpu_s, wall, steps = run_cost(log)
    cells = c.n[0] * c.n[1] * c.n[2]
    ranks = len(glob.glob("processor[0-9]*")) or 1
    ns = 1e9 * cpu_s * ranks / (steps * cells) if steps else None   # rank 0's CPU x ranks
    full = pc.Case("full")
    dtFull = full_step(full)
    stepsFull = (full.spinUp + full.endTime) / dtFull
    cellsFull = full.n[0] * full.n[1] * full.n[2]
    out = {
        "case": os.path.basename(os.getcwd()), "scale": c.scale,
        "what": "Kidanemariam & Uhlmann (2014) case %s, %s variant: D/dx %d, %d x %d x %d cells, "
                "%d particles, mode coupled from t = %g D/u_b" % (
                    os.path.basename(os.getcwd()), c.scale, c.res, c.n[0], c.n[1], c.n[2], len(ids), t0),
        "command": "tutorials/ibmDemFoam/%s/Allrun -%s" % (os.path.basename(os.getcwd()), c.scale),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": {"cpu": cpu()[0], "vector extensions": cpu()[1], "cores": os.cpu_count()},
        "cores used": ranks,
        "particles": {"at the start": len(x0), "at the end": len(ids)},
        "simulated time [H/u_b]": (tEnd - t0) / c.H,
        "simulated time [D/u_g]": (tEnd - t0) * ug,
        "bed height h_b [D]": {"start": hb0, "end": bed[-1][1] if bed else None},
        "bed rms amplitude [D]": {"start": bed[0][4] if bed else None, "end": bed[-1][4] if bed else None},
        "bed min, max at the end [D]": [bed[-1][2], bed[-1][3]] if bed else None,
        "particles moved more than 1 D downstream (modulo L_x)": sum(1 for m in moved if m > 1),
        "largest downstream displacement [D] (modulo L_x)": max(moved) if moved else 0,
        "mean downstream displacement [D] (modulo L_x; from the flux integral)": [mean(moved), meanFromFlux],
        "averages from t [D/u_b]": tAv,
        "Shields number Theta (bedFlowParameters)": Theta,
        "Galileo number Ga (bedFlowParameters)": Ga,
        "particle flux <q_p> [D u_b]": qp,
        "particle flux over %s" % unit: ours,
        "reference": refName, "reference value": ref,
        "ratio to the reference": ours / ref if ref > 0 else None,
        "bulk velocity u_b over the fluid height (range)": [min(ubs), max(ubs)] if ubs else None,
        "forcing residual max |U_d - U| / u_b (largest, last)": [max(resid), resid[-1]] if resid else None,
        "coupled stage": {"steps": steps, "wall time [s]": wall, "CPU time [s]": cpu_s,
                          "CPU time per cell-step [ns]": ns,
                          "steps predicted from the time-step bounds": (tEnd - t0) / full_step(c)},
        "full-scale projection (this run's CPU time per cell-step, perfect scaling)": {
            "cells": cellsFull, "particles": full.N, "time step [D/u_b]": dtFull,
            "steps": stepsFull,
            "core-hours": ns * 1e-9 * cellsFull * stepsFull / 3600 if ns else None,
            "paper (all three cases)": "5e6 core-hours on SuperMUC"},
    }
    with open("report.json", "w") as f:
        json.dump(out, f, indent=1)
    if results:
        path = os.path.join(os.environ.get("IBMDEM_PROJECT_DIR", os.path.join("..", "..", "..")),
                            "tests", "results", results)
        with open(path, "w") as f:
            json.dump(out, f, indent=1)
    print("particles %d -> %d, h_b %.4g -> %.4g D, rms %.3g -> %.3g D; %d moved > 1 D (largest %.3g D), "
          "mean displacement %.3g D (flux integral)"
          % (len(x0), len(ids), hb0, out["bed height h_b [D]"]["end"] or 0,
             out["bed rms amplitude [D]"]["start"] or 0, out["bed rms amplitude [D]"]["end"] or 0,
             out["particles moved more than 1 D downstream (modulo L_x)"],
             out["largest downstream displacement [D] (modulo L_x)"], meanFromFlux))
    print("Theta %.4g, Ga %.4g: <q_p>/%s = %.4g against %s = %.4g (ratio %s)"
          % (Theta, Ga, unit.split(" =")[0], ours, refName.split(" (")[0], ref,
             "%.3g" % (ours / ref) if ref > 0 else "-"))
    if ns:
        print("%d steps, %.0f ns CPU per cell-step: the full case (%.3g cells, %.3g steps) "
              "projects to %.3g core-hours" % (steps, ns, cellsFull, stepsFull,
                                              out["full-scale projection (this run's CPU time per cell-step, perfect scaling)"]["core-hours"]))
    print("Figures: %s/report.json" % os.getcwd())
