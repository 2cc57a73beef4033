#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's validation and performance tables, from tests/results/*.json.

    python3 tests/tools/readmeTables.py           # print the two tables
    python3 tests/tools/readmeTables.py --write   # rewrite them in README.md
    python3 tests/tools/readmeTables.py --check   # exit 1 if README.md differs

One row per case: the current figure of each result file (the rule that picks
it is in the case's function below).  The tables sit in README.md between
<!-- tables:begin --> and <!-- tables:end -->; tests/unit/docs/test_readmeTables.py
checks that they equal this script's output.
"""
import argparse
import json
import os
import sys

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = os.path.join(PROJECT, "tests", "results")
README = os.path.join(PROJECT, "README.md")
BEGIN, END = "<!-- tables:begin -->", "<!-- tables:end -->"


def load(name):
    with open(os.path.join(RESULTS, name)) as fh:
        return json.load(fh)


def pct(x):
    """A relative error in percent: two decimals below 1%, one above."""
    return ("%+.2f%%" if abs(x) < 0.01 else "%+.1f%%") % (100 * x)


def secs(t):
    if t is None:
        return "–"
    if t < 120:
        return "%.0f s" % t
    if t < 7200:
        return "%.0f min" % (t / 60)
    return "%.1f h" % (t / 3600)


def val(x):
    return x["value"] if isinstance(x, dict) else x


def convection(r):
    """A row's RK3 convection; rows without the key ran linear."""
    c = r.get("convection", "linear")
    return "linear" if c == "Gauss linear" else c


def current(runs):
    """The rows of the default convection (fourthOrder) and no mark; while
    none has run, linear's, marked."""
    new = [r for r in runs if convection(r) == "fourthOrder"]
    return (new, "") if new else (runs, " (convection linear)")


# ---------------------------------------------------------------- validation
# each returns (case, reference, resolution, error, wall time on 1 core, file)

def stokes_array():
    runs = [r for r in load("stokes-array.json")["runs"]
            if r["retraction"] == 0.3 and r["solid fraction"] == 0.216]
    r = max(runs, key=lambda r: r["D/dx"])
    return ("Stokes flow through a cubic array, φ 0.216", "Zick & Homsy 1982, K = 7.442",
            "D/dx %.0f" % r["D/dx"], pct(r["relative error"]) + " in K",
            secs(r["wall time [s]"]), "stokes-array.json")


def rotating_sphere():
    d = load("rotating-sphere.json")["runs"]
    ext = [r for r in d if "extrapolated ratio" in r and r["retraction"] == 0.3][-1]
    t = sum(r["wall time [s]"] for r in d if "wall time [s]" in r and r["retraction"] == 0.3)
    return ("sphere turning in fluid at rest (Stokes)", "T = 8πμa³ω",
            "D/dx %d" % ext["D/dx"], pct(ext["relative error"]) + " in T (box → ∞)",
            secs(t), "rotating-sphere.json")


def couette_sphere():
    runs = [r for r in load("couette-sphere.json")["runs"]
            if r["operators"] == "cartesian" and r["H/D"] == 5.0]
    r = max(runs, key=lambda r: r["D/dx"])
    return ("free sphere in plane Couette flow", "ω = G/2 (Stokes)", "D/dx %d" % r["D/dx"],
            pct(r["relative error"]) + " in ω", secs(r["wall time [s]"]), "couette-sphere.json")


def sphere_re100():
    runs, mark = current(load("sphere-re100.json")["runs"])
    r = max(runs, key=lambda r: r["box / D"][0])
    return ("fixed sphere, Re 100", "Johnson & Patel 1999, Cd = 1.087",
            "D/dx %d, box %d×%d×%d D" % ((r["D/dx"],) + tuple(r["box / D"])),
            pct(r["relative error"]) + " in Cd" + mark, secs(r["wall time [s]"]),
            "sphere-re100.json")


def settling_sphere():
    runs, mark = current([r for r in load("settling-sphere.json")["runs"]
                          if r["mode"] == "coupled" and r["fringe"]
                          and r["retraction [dx]"] == 0.3 and r["start"] == "rest"
                          and r["box / D"][1] == 16.0])
    r = max(runs, key=lambda r: r["D/dx"])
    return ("free sphere settling, Ga 144, ρ_p/ρ_f 1.5", "Uhlmann & Dušek 2014, Re = 185.08",
            "D/dx %d" % r["D/dx"], pct(r["relative error"]) + " in Re" + mark,
            secs(r["wall time [s]"]), "settling-sphere.json")


def ten_cate():
    runs, mark = current(load("ten-cate-e2.json")["runs"])
    r = min(runs, key=lambda r: r["cells"])
    return ("sphere settling onto a wall, E2", "ten Cate et al. 2002, u_max/u_∞ = 0.953",
            "D/dx %.2f" % r["D/dx"],
            pct(r["relative error of u_max/u_inf"]) + " in u_max" + mark,
            secs(r["wall time [s]"]), "ten-cate-e2.json")


def galilean_settling():
    runs, mark = current([r for r in load("galilean-settling.json")["runs"]
                          if r.get("inner-fluid volume") == "moving" and r["U_x [u_g]"] > 0
                          and not r["given motion"]])
    r = max(runs, key=lambda r: (r["D/dx"], r["U_x [u_g]"]))
    return ("free sphere settling across a stream, Ga 28", "the same sphere at U_x = 0",
            "D/dx %d, U_x %g u_g" % (r["D/dx"], r["U_x [u_g]"]),
            pct(r["error"]) + " in the settling velocity" + mark, secs(r["wall time [s]"]),
            "galilean-settling.json")


def laminar_bedload():
    """One row per resolution of the series of the current code (the error
    budget's factor runs aside); while a resolution has no point of the
    default convection, its series of convection linear, marked."""
    points = load("laminar-bedload.json")["points"]
    cur = [p for k, p in points.items() if "before" not in k and "error at Theta_Pois" in p
           and (p.get("factors") or {"convection": "fourthOrder"}) in (
               {"convection": "fourthOrder"}, {"convection": "linear"})]
    rows = []
    for res in sorted({p["cost"]["D/dx"] for p in cur}):
        pts, mark = current([p for p in cur if p["cost"]["D/dx"] == res])
        errs = sorted(p["error at Theta_Pois"] for p in pts)
        thetas = sorted(p["Theta_Pois target"] for p in pts)
        t = max(p["cost"]["coupled wall time [s]"] for p in pts)
        # a series still running: how far its points have come after the release
        ran = max(p["averaging window (t u_g/D)"][1] - p["released at (t u_g/D)"] for p in pts)
        span = "Θ %g–%g" % (thetas[0], thetas[-1]) if len(thetas) > 1 else "Θ %g" % thetas[0]
        partial = ran < 290
        stopped = all(p.get("state", "").startswith("stopped") for p in pts)
        rows.append(("laminar bedload, %s%s" % (span, "" if not partial else ", stopped"
                                                if stopped else ", running"),
                     "Kidanemariam & Uhlmann 2014 (IJMF), 1.66 Θ^3.08",
                     "D/dx %d, Ga 3" % res,
                     ("%s to %s in q_p" % (pct(errs[0]), pct(errs[-1])) if len(errs) > 1
                      else "%s in q_p" % pct(errs[0])) + mark,
                     secs(t) + (" for the first %.0f of 300 D/u_g" % ran if partial
                                else " a point"), "laminar-bedload.json"))
    return rows


def channel(key, label):
    r = load("channel180.json")["runs"][key]
    e = r["ReTau"]["relativeError"]
    err = ("%s in Re_τ, " % pct(e) if e is not None else "") + \
        "%.1f%% in U+" % (100 * r["UPlusL2Error"]["value"])
    ref = "Moser, Kim & Mansour 1999, Re_τ 178"
    if e is None:
        ref += " (closed channel)"
    return (label, ref, key.split("-")[1] + " cells",
            err, secs(r["cost"]["wallTime"]), "channel180.json")


def tutorial(name):
    d = load(name + "-reduced.json")
    # "formula (source)" -> "source, formula"
    formula, _, source = d["reference"].rpartition(" (")
    source = source.rstrip(")").replace("laminar fit, ", "")
    ref = "%s, %s" % (source, formula.replace("Theta", "Θ")) if source else formula
    return ("%s reduced (`Allrun -reduced`)" % name, ref,
            d["what"].split(": ")[1].split(",")[0] if ": " in d["what"] else "",
            pct(d["ratio to the reference"] - 1) + " in ⟨q_p⟩",
            secs(d["coupled stage"]["wall time [s]"]), name + "-reduced.json")


VALIDATION = [stokes_array, rotating_sphere, couette_sphere, sphere_re100, settling_sphere,
              ten_cate, galilean_settling, laminar_bedload,
              lambda: channel("fine-96x96x96", "turbulent channel, Re_τ 180"),
              lambda: channel("open-64x32x64", "open channel, Re_τ 180"),
              lambda: tutorial("LC1"), lambda: tutorial("LC2"), lambda: tutorial("TO1")]


# --------------------------------------------------------------- performance
# each returns (what, figure, against, file)

def dem_vs_liggghts():
    r = load("dem-vs-liggghts.json")["ratio demFoam / LIGGGHTS, particle-steps per second"]
    v = [val(x) for x in r.values()]
    return ("DEM, 10⁴ and 10⁵ particles, 1–2 ranks", "%.2f–%.2f× LIGGGHTS per core"
            % (min(v), max(v)), "LIGGGHTS (Debian), same contacts", "dem-vs-liggghts.json")


def fluid_step():
    r = load("fluid-step.json")["ratio pimpleFoam / ibmDemFoam, time per step"]
    return ("fluid step, laminar channel, 1 rank, `convection linear`",
            "%.1f× faster (%.1f× explicit)"
            % (val(r["1 ranks"]), val(r["1 ranks, ibmDemFoam explicit"])),
            "pimpleFoam (Debian v1912)", "fluid-step.json")


def fluid_step_convection():
    r = load("fluid-step-convection.json")["results"]
    ns = lambda k: val(r[k]["1 ranks"]["time per cell-step (ns)"])
    four, lin = ns("ibmDemFoam explicit fourthOrder"), ns("ibmDemFoam explicit")
    return ("fluid step, explicit viscous, 1 rank: `convection fourthOrder` (the default)",
            "%.0f ns per cell-step, %.2f× `linear`'s %.0f" % (four, four / lin, lin),
            "the same step with `convection linear`", "fluid-step-convection.json")


def pressure_solver():
    d = load("pressure-solver.json")
    r = d["results"]["1 ranks"]
    fft, gamg = val(r["FFT"]["time per solve"]), val(r["GAMG"]["time per solve"])
    return ("Poisson solve, %s cells, 1 rank" % "×".join(str(n) for n in d["case"]["mesh"]),
            "%.3f s, %.0f× faster" % (fft, gamg / fft), "GAMG", "pressure-solver.json")


def fluid_scaling():
    g = load("fluid-scaling.json")["grids"][-1]
    t1 = val(g["results"]["ibmDemFoam"]["1 rank"]["time per cell-step"])
    return ("fluid step, %s cells, 1 rank" % "×".join(str(n) for n in g["cells"]),
            "%.0f ns per cell-step" % t1, "–", "fluid-scaling.json")


def ibm_cost():
    r = load("ibm.json")["results"][0]
    return ("immersed-boundary forcing, fixed bed, 1 rank", "%.0f ns per marker-pass"
            % val(r["forcing cost"]), "goal %.0f ns" % val(r["goal"]), "ibm.json")


def coupled_step():
    rs = [r for r in load("coupled-step.json")["results"] if r["mode"] == "coupled"
          and r["ranks"] == 1]
    r = rs[-1]
    share = val(r["immersed boundary + particle equations + DEM, share of the step"])
    linear = "fourthOrder" not in load("coupled-step.json").get("settings", "")
    return ("coupled step, mobile bed, 1 rank%s" % (", `convection linear`" if linear else ""),
            "%.0f%% of the step in particles and forcing" % share, "goal 50%",
            "coupled-step.json")


def tutorial_cost(name):
    d = load(name + "-reduced.json")
    return ("%s reduced, coupled stage, 1 core" % name, "%.0f ns CPU per cell-step"
            % d["coupled stage"]["CPU time per cell-step [ns]"], "–", name + "-reduced.json")


PERFORMANCE = [dem_vs_liggghts, fluid_step, fluid_step_convection, pressure_solver, fluid_scaling, ibm_cost,
               coupled_step, lambda: tutorial_cost("LC1"), lambda: tutorial_cost("TO1")]


def rows(functions):
    out = []
    for f in functions:
        try:
            r = f()
            # a function gives one row, or a list of rows
            out.extend(r if isinstance(r, list) else [r])
        except (KeyError, IndexError, ValueError, TypeError, OSError) as e:
            out.append(None)
            print("readmeTables: %s skipped (%s: %s)" % (getattr(f, "__name__", "row"),
                                                          type(e).__name__, e), file=sys.stderr)
    return [r for r in out if r]


def tables():
    lines = [BEGIN, "",
             "| case | reference | resolution | error | wall time, 1 core | result |",
             "|---|---|---|---|---|---|"]
    for r in rows(VALIDATION):
        lines.append("| %s | %s | %s | %s | %s | `%s` |" % r)
    lines += ["", "| performance | figure | against | result |", "|---|---|---|---|"]
    for r in rows(PERFORMANCE):
        lines.append("| %s | %s | %s | `%s` |" % r)
    lines += ["", END]
    return "\n".join(lines)


def replaced(text, new):
    a, b = text.find(BEGIN), text.find(END)
    if a < 0 or b < a:
        raise SystemExit("README.md has no %s ... %s block" % (BEGIN, END))
    return text[:a] + new + text[b + len(END):]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--write", action="store_true", help="rewrite the tables in README.md")
    p.add_argument("--check", action="store_true", help="exit 1 if README.md differs")
    a = p.parse_args()
    new = tables()
    if not (a.write or a.check):
        print(new)
        return 0
    with open(README) as fh:
        text = fh.read()
    out = replaced(text, new)
    if a.check:
        return 0 if out == text else 1
    with open(README, "w") as fh:
        fh.write(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
