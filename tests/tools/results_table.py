#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Print the README's results table (markdown) from tests/results/*.json."""
import json
import os

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results")


def load(name):
    path = os.path.join(RESULTS, name + ".json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def vector_unit(d):
    """AVX-512 or AVX2, from the machine record (the model name does not tell them apart)."""
    ext = (d.get("machine") or {}).get("vector extensions") or []
    return "AVX-512" if "avx512f" in ext else "AVX2" if "avx2" in ext else "vector unit not recorded"


def fluid_rows(name, label, split=""):
    d = load(name)
    if not d:
        return []
    rows = []
    acc = d.get("Poiseuille accuracy at this resolution and deltaT")
    err = ""
    if acc:
        err = ", Poiseuille L2 error %.2e vs %.2e" % (
            acc["ibmDemFoam"]["L2 error of u"]["value"], acc["pimpleFoam"]["L2 error of u"]["value"])
    for ranks in ("1 ranks", "2 ranks"):
        p = d["results"]["pimpleFoam"][ranks]["time per cell-step (ns)"]["value"]
        for v in ("ibmDemFoam", "ibmDemFoam explicit"):
            if v not in d["results"]:
                continue
            i = d["results"][v][ranks]["time per cell-step (ns)"]["value"]
            rows.append("| %s | 128x64x64 laminar channel, %s%s | %s %.0f ns/cell-step, "
                        "pimpleFoam %.0f%s | pimpleFoam/%s = %.2f | %s |"
                        % (label, ranks.replace(" ranks", " rank(s)"), split, v, i, p, err, v,
                           p / i, d["date"][:10]))
    return rows


def main():
    print("| benchmark | configuration | figures | ratio | date |")
    print("|---|---|---|---|---|")
    for row in fluid_rows("fluid-baseline", "fluid step, generic operators, GAMG "
                                            "(`fluid-baseline.json`)"):
        print(row)
    for row in fluid_rows("fluid-step", "fluid step, cartesian operators (`fluid-step.json`)"):
        print(row)
    for row in fluid_rows("fluid-step-ysplit", "fluid step, cartesian operators, 2 ranks split "
                          "in y (`fluid-step-ysplit.json`)", ", (1 n 1)"):
        if "1 rank(s)" not in row:
            print(row)
    for name in ("fluid-scaling", "fluid-scaling-large", "fluid-scaling-large-explicit",
                 "fluid-scaling-large-explicit-rerun"):
        d = load(name)
        for g in (d or {}).get("grids", []):
            for v, res in g["results"].items():
                one = res["1 rank"]["time per cell-step"]["value"]
                two = "; ".join("%s %.0f ns (efficiency %.2f)" % (
                    k.replace("2 ranks, ", ""), e["time per cell-step"]["value"],
                    e["parallel efficiency"]["value"]) for k, e in res.items() if k != "1 rank")
                print("| fluid step scaling (`%s.json`) | %s, %s, %s | 1 rank %.0f ns/cell-step; "
                      "2 ranks: %s | efficiency t1/(2 t2) vs 1 rank | %s |"
                      % (name, "x".join(map(str, g["cells"])),
                         "Crank-Nicolson" if v == "ibmDemFoam" else "explicit", vector_unit(d),
                         one, two, d["date"][:10]))
    d = load("pressure-solver")
    if d:
        for ranks in d["results"]:
            r = d["results"][ranks]
            label = {"1 ranks": "1 rank", "2 ranks": "2 ranks split in x"}.get(ranks, ranks)
            print("| Poisson solve (`pressure-solver.json`) | 128^3 channel, %s, tolerance 1e-6, %s | "
                  "FFT %.0f ns/cell, GAMG %.0f, GAMG-PCG %.0f | GAMG/FFT = %.0f, GAMG-PCG/FFT = %.0f | %s |"
                  % (label, vector_unit(d), r["FFT"]["time per cell"]["value"],
                     r["GAMG"]["time per cell"]["value"], r["GAMGPCG"]["time per cell"]["value"],
                     r["GAMG"]["ratio to FFT (time)"]["value"],
                     r["GAMGPCG"]["ratio to FFT (time)"]["value"], d["date"][:10]))
    d = load("dem-vs-liggghts")
    if d:
        ours = d["results"]["demFoam"]
        baseline = d.get("baseline LIGGGHTS run of each configuration", {})
        for key in ours:
            theirs = d["results"][baseline.get(key, "LIGGGHTS")]
            print("| DEM settle (`dem-vs-liggghts.json`) | %s | demFoam %.2e particle-steps/s, "
                  "LIGGGHTS %.2e | demFoam/LIGGGHTS = %.2f | %s |"
                  % (key.replace(" ranks", " rank(s)"),
                     ours[key]["particle-steps per second"]["value"],
                     theirs[key]["particle-steps per second"]["value"],
                     ours[key]["particle-steps per second"]["value"]
                     / theirs[key]["particle-steps per second"]["value"], d["date"][:10]))
    d = load("ibm")
    if d:
        for r in d["results"]:
            print("| immersed-boundary forcing (`ibm.json`) | fixed bed at D/dx 10, %d x %d x %d "
                  "cells, %.3f markers per cell (LC1 %.3f), %d rank(s) | %.0f ns per marker-pass; "
                  "%.0f%% of the step (%.0f ns/cell-step) | goal 100 ns: %.2f; goal 50%% | %s |"
                  % (tuple(d["grid"]) + (d["markers per cell"], d["LC1 markers per cell"],
                                         r["ranks"], r["forcing cost"]["value"],
                                         r["share of the step"]["value"], r["step"]["value"],
                                         r["ratio to the goal"], d["date"][:10])))
    d = load("coupled-step")
    if d:
        for r in d["results"]:
            print("| coupled step (`coupled-step.json`) | released bed at D/dx 10, %d x %d x %d "
                  "cells, %.3f markers per cell (LC1 %.3f), mode %s, %d rank(s) | %.3f s per step: "
                  "fluid %.3f, forcing %.3f, particle equations %.3f, DEM %.3f | immersed "
                  "boundary + particles %.0f%% of the step (goal 50%%); %.2f x the fixed bed | %s |"
                  % (tuple(d["grid"]) + (d["markers per cell"], d["LC1 markers per cell"],
                                         r["mode"], r["ranks"], r["step"]["value"],
                                         r["fluid"]["value"],
                                         r["immersed-boundary forcing"]["value"],
                                         r["particle equations"]["value"], r["DEM"]["value"],
                                         r["immersed boundary + particle equations + DEM, share "
                                           "of the step"]["value"],
                                         r["step against the fixed bed (baseline, same "
                                           "invocation)"], d["date"][:10])))
    d = load("bed-analysis-cost")
    if d:
        f = d["figures"]
        key = "fluid + immersed boundaries, writeFields no"
        print("| bed analysis (`bed-analysis-cost.json`) | LC1channel grid, %d spheres, 1 rank | "
              "%.3f s per analysis (%.3f with the phi_p fields); step %.3f s with the fixed "
              "immersed bed | %.1f steps per analysis: %.1f%% at writes every 50 steps, "
              "5%% from %.0f | %s |"
              % (d["resolution"]["particles"], f["analysis per write time, " + key]["value"],
                 f["analysis per write time, fluid + immersed boundaries, writeFields yes"]["value"],
                 f["step, fluid + immersed boundaries"]["value"],
                 f["analysis in steps, " + key]["value"],
                 f["added at the tutorial's write interval (50 steps), " + key]["value"],
                 f["steps per write for 5%, " + key]["value"], d["date"][:10]))

    print("\nMachine: %d cores. Regenerate with `python3 tests/tools/results_table.py`."
          % os.cpu_count())
    validation_table()


def validation_table():
    """Validation cases: our value against the reference, with resolution and cost."""
    print("\n| validation case | resolution, box | ours | reference | error | wall time, cores |")
    print("|---|---|---|---|---|---|")
    d = load("stokes-array")
    for r in (d or {}).get("runs", []):
        print("| Stokes array (`stokes-array.json`), solid fraction %.3f, retraction %.1f | "
              "D/dx %.1f, %d cells | K = %.3f | %.3f (Zick & Homsy 1982) | %+.1f%% | %.0f s, 1 |"
              % (r["solid fraction"], r["retraction"], r["D/dx"], r["cells"], r["K"],
                 r["reference K"], 100 * r["relative error"], r["wall time [s]"]))
    d = load("rotating-sphere")
    for r in (d or {}).get("runs", []):
        if "extrapolated ratio" in r:
            print("| rotating sphere (`rotating-sphere.json`), retraction %.1f | D/dx %d, "
                  "boxes 3 D and 4.5 D, extrapolated | T/(8 pi mu a^3 omega) = %.4f | 1 (Stokes) "
                  "| %+.1f%% | see the JSON |" % (r["retraction"], r["D/dx"],
                                                 r["extrapolated ratio"],
                                                 100 * r["relative error"]))
    d = load("sphere-re100")
    for r in (d or {}).get("runs", []):
        print("| sphere at Re 100 (`sphere-re100.json`)%s | D/dx %d, box %s D | Cd = %.3f | "
              "%.3f (Johnson & Patel 1999) | %+.1f%% | %.0f s, 1 |"
              % (", fringe region" if r.get("fringe region (last quarter of the box)")
                 else ", periodic (the wake re-enters)",
                 r["D/dx"], "x".join(str(b) for b in r["box / D"]), r["Cd"], r["reference Cd"],
                 100 * r["relative error"], r["wall time [s]"]))
    d = load("channel180")
    for name, r in ((d or {}).get("runs") or {}).items():
        ure = r.get("UPlusL2Error") or {}
        print("| turbulent channel (`channel180.json`), %s | %s cells, box %s | Re_tau = %.1f%s | "
              "178.12 (Moser, Kim & Mansour 1999) | %s | %.0f s, %d |"
              % (name, "x".join(str(c) for c in r["resolution"]["cells"]), r["box"],
                 r["ReTau"]["value"],
                 ", U+ L2 error %.2f%%" % (100 * ure["value"]) if "value" in ure and "open" not in name else "",
                 "%+.1f%%" % (100 * r["ReTau"]["relativeError"])
                 if r["ReTau"].get("relativeError") is not None and "open" not in name
                 else "no reference (open channel)",
                 r["cost"]["wallTime"], r["cost"]["cores"]))
    d = load("fixed-bed")
    if d:
        print("| fixed bed (`fixed-bed.json`), %d spheres, %d steps | D/dx 10, %d x %d x %d | "
              "velocity inside the spheres %.2g u_b (mean), %.2g (largest); flow rate to %.1g | "
              "goal < 1%% of u_b | | %.0f s, 1 |"
              % ((d["bed"]["particles"], d["steps"]) + tuple(d["grid"]) + (
                  d["velocity inside the spheres, mean / u_b"],
                  d["velocity inside the spheres, largest / u_b"],
                  d["largest deviation of the bulk velocity from its target (relative)"],
                  d["wall time [s]"])))
    d = load("settling-sphere")
    for r in (d or {}).get("runs", []):
        Re = r.get("terminal Re (mean of the last quarter)")
        if Re is None:
            continue
        print("| settling sphere Ga 144, density ratio 1.5 (`settling-sphere.json`)%s | D/dx %d, "
              "box %s D, retraction %s | Re = %.1f | 185.08 (Uhlmann & Dusek 2014) | %+.1f%% | "
              "%.0f s, %d |"
              % (", inflow + fringe" if r.get("fringe") else ", periodic (the wake re-enters)",
                 r["D/dx"], "x".join("%.3g" % b for b in r["box / D"]),
                 r.get("retraction [dx]", 0.3), Re,
                 100 * (Re / 185.08 - 1), r["wall time [s]"], r["cores"]))
    d = load("ten-cate-e2")
    for r in (d or {}).get("runs", []):
        print("| ten Cate E2, sphere settling onto a wall (`ten-cate-e2.json`) | D/dx %.2f, box "
              "%s m (periodic in x, z) | u_max/u_inf = %.3f | 0.953 (ten Cate et al. 2002) | "
              "%+.1f%% | %.0f s, %d |"
              % (r["D/dx"], "x".join("%.3g" % b for b in r["box [m]"]), r["u_max/u_inf"],
                 100 * (r["u_max/u_inf"] / 0.953 - 1), r["wall time [s]"], r["cores"]))
    d = load("couette-sphere")
    for r in (d or {}).get("runs", []):
        print("| free sphere in Couette flow (`couette-sphere.json`), %s operators | D/dx %d, "
              "box %s D | omega = %.4f G/2 | G/2 (Stokes) | %+.2f%% | %.0f s, %d |"
              % (r["operators"], r["D/dx"], "x".join("%.3g" % b for b in r["box / D"]),
                 r["omega_z / (-G/2) (mean of the last quarter)"], 100 * r["relative error"],
                 r["wall time [s]"], r["cores"]))
    d = load("coupled-hard-cases")
    for r in (d or {}).get("rising", []):
        Re = r.get("terminal Re (mean of the last quarter)")
        if Re is None or r.get("density ratio", 1.5) == 1.5:
            continue
        print("| light sphere rising, density ratio %.1f (`coupled-hard-cases.json`) | D/dx %d | "
              "Re = %.1f | the heavy sphere's (same Ga, same grid) | see the JSON | %.0f s, %d |"
              % (r["density ratio"], r["D/dx"], Re, r["wall time [s]"], r["cores"]))
    d = load("released-bed")
    if d:
        print("| released bed (`released-bed.json`), %d spheres free, %d steps | D/dx 10, %d x %d "
              "x %d | %d of %d particles kept, largest particle speed %.2g u_b, largest overlap "
              "%.2g Delta_c, flow rate to %.1g | robustness: no blow-up, none lost | | %.0f s, 1 |"
              % ((d["bed"]["particles"], d["steps"]) + tuple(d["grid"]) + (
                  d["particles at the end"], d["particles at the start"],
                  d["largest particle velocity component at the end / u_b"],
                  d["largest overlap / Delta_c over the run"],
                  d["largest deviation of the bulk velocity from its target (relative)"],
                  d["wall time [s]"])))
    for case in ("LC1", "LC2"):
        d = load(case + "-reduced")
        if d:
            c = d["coupled stage"]
            print("| %s reduced (`%s-reduced.json`), %d spheres free, %.0f D/u_g | D/dx 10, %s | "
                  "<q_p>/q_v = %.4f at Theta %.3f; %d of %d kept, rms amplitude %.2f -> %.2f D | "
                  "1.66 Theta^3.08 = %.4f (laminar fit) | %+.0f%% (small box, short run) | "
                  "%.0f s, 1 |"
                  % (case, case, d["particles"]["at the start"], d["simulated time [D/u_g]"],
                     d["what"].split("D/dx 10, ")[1].split(",")[0],
                     d["particle flux over q_v = Ga^2 nu"], d["Shields number Theta (bedFlowParameters)"],
                     d["particles"]["at the end"], d["particles"]["at the start"],
                     d["bed rms amplitude [D]"]["start"], d["bed rms amplitude [D]"]["end"],
                     d["reference value"], 100 * (d["ratio to the reference"] - 1),
                     c["wall time [s]"]))
    d = load("TO1-reduced")
    if d:
        c = d["coupled stage"]
        print("| TO1 reduced (`TO1-reduced.json`), %d spheres free, %.0f D/u_g after a fixed-bed "
              "spin-up | D/dx 5, %s | <q_p>/q_i = %.3f at Theta %.3f (the coupled run's second half); "
              "%d of %d kept, h_b %.1f -> %.1f D | 4.93 (Theta - 0.047)^1.6 = %.3g (Wong & Parker) | "
              "%+.0f%% (20 H/u_b of onset in a minimal box, against Theta after the bed's "
              "dilation: `tutorials/ibmDemFoam/TO1/README.md`) | %.0f s, 1 |"
              % (d["particles"]["at the start"], d["simulated time [D/u_g]"],
                 d["what"].split("D/dx 5, ")[1].split(",")[0],
                 d["particle flux over q_i = u_g D"], d["Shields number Theta (bedFlowParameters)"],
                 d["particles"]["at the end"], d["particles"]["at the start"],
                 d["bed height h_b [D]"]["start"], d["bed height h_b [D]"]["end"],
                 d["reference value"], 100 * (d["ratio to the reference"] - 1), c["wall time [s]"]))
    d = load("galilean-settling")
    for r in (d or {}).get("runs", []):
        if "error" not in r:
            continue
        if r.get("given motion"):
            print("| sphere of given motion moving with a stream at U_x %g u_g across the grid "
                  "(`galilean-settling.json`), Ga 28.37 | D/dx %d, %d cells | drag %.4f | %.4f "
                  "(held in the stream: Galilean invariance) | %+.1f%% | %.0f s, 1 |"
                  % (r["U_x [u_g]"], r["D/dx"], r["cells"],
                     r["drag, moving with the stream [rho u_g^2 D^2]"],
                     r["drag, held [rho u_g^2 D^2]"], 100 * r["error"], r["wall time [s]"]))
            continue
        print("| free sphere settling in a uniform stream (`galilean-settling.json`), Ga 28.37, "
              "density ratio 2.5, U_x %g u_g, virtual mass %g, inner fluid %s%s, dt x %g | "
              "D/dx %d, %d cells | "
              "settling %.3f u_g | %.3f u_g (the same at U_x = 0: Galilean invariance) | "
              "%+.1f%% | %.0f s, 1 |"
              % (r["U_x [u_g]"], r["virtual mass"], r["inner fluid"],
                 "" if r["inner-fluid volume"] == "-" else " (volume %s)" % r["inner-fluid volume"],
                 r["time-step factor"], r["D/dx"], r["cells"],
                 r["settling velocity [u_g] (mean of the last quarter)"],
                 r["reference (U_x = 0, same D/dx and virtual mass) [u_g]"],
                 100 * r["error"], r["wall time [s]"]))
    d = load("laminar-bedload")
    for name, r in sorted((d or {}).get("points", {}).items()):
        q, c = r["q_p / q_v"], r["cost"]
        print("| laminar bedload (`laminar-bedload.json`), %s | D/dx %d, %d cells, %d spheres | "
              "<q_p>/q_v = %.3g +- %.2g (drift %+.0f%% over the window) at Theta %.3f (bed shear), "
              "Theta_Pois %.3f | 1.66 Theta^3.08 = %.3g (bed shear), %.3g (Theta_Pois) | "
              "%+.0f%%, %+.0f%% | %.0f s, %d |"
              % (name, c["D/dx"], c["cells"], c["particles"], q["value"], q["standard error"],
                 100 * q["drift: last block / first block - 1"],
                 r["Theta (bed shear, bedFlowParameters)"]["value"],
                 r["Theta_Pois = 6 nu u_b/(h_f u_g^2), measured h_f"],
                 r["reference 1.66 Theta^3.08 at Theta (bed shear)"],
                 r["reference 1.66 Theta^3.08 at Theta_Pois"],
                 100 * r["error at Theta (bed shear)"], 100 * r["error at Theta_Pois"],
                 c["settle wall time [s]"] + c["spin-up wall time [s]"] + c["coupled wall time [s]"],
                 c["cores"]))
    d = load("spin-up-trigger")
    for name, r in sorted((d or {}).get("cases", {}).items()):
        flag = [v for k, v in r.items() if k.startswith("turbulent")][0]
        print("| spin-up trigger (`spin-up-trigger.json`): open channel, %s | H/%d, %d cells, "
              "40 H/u_b | min v_rms over t > 20 H/u_b = %.2f u_tau | 0.2 u_tau (turbulence "
              "sustained) | %s | %.0f s, 1 |"
              % (name, r["grid"][1], r["cells"], r["min v_rms / u_tau over t > 20"],
                 "turbulent" if flag else "decays", r["wall time [s]"]))

if __name__ == "__main__":
    main()
