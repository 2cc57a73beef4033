#!/usr/bin/env python3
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


def fluid_rows(name, label):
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
        i = d["results"]["ibmDemFoam"][ranks]["time per cell-step (ns)"]["value"]
        p = d["results"]["pimpleFoam"][ranks]["time per cell-step (ns)"]["value"]
        rows.append("| %s | 128x64x64 laminar channel, %s | ibmDemFoam %.0f ns/cell-step, "
                    "pimpleFoam %.0f%s | pimpleFoam/ibmDemFoam = %.2f | %s |"
                    % (label, ranks.replace(" ranks", " rank(s)"), i, p, err, p / i,
                       d["date"][:10]))
    return rows


def main():
    print("| benchmark | configuration | figures | ratio | date |")
    print("|---|---|---|---|---|")
    for row in fluid_rows("fluid-baseline", "fluid step, generic operators, GAMG "
                                            "(`fluid-baseline.json`)"):
        print(row)
    for row in fluid_rows("fluid-step", "fluid step, cartesian operators (`fluid-step.json`)"):
        print(row)
    d = load("pressure-solver")
    if d:
        for ranks in ("1 ranks", "2 ranks"):
            r = d["results"][ranks]
            print("| Poisson solve (`pressure-solver.json`) | 128^3 channel, %s, tolerance 1e-6 | "
                  "FFT %.0f ns/cell, GAMG %.0f, GAMG-PCG %.0f | GAMG/FFT = %.0f, GAMG-PCG/FFT = %.0f | %s |"
                  % (ranks.replace(" ranks", " rank(s)"), r["FFT"]["time per cell"]["value"],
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
    print("\nMachine: %d cores. Regenerate with `python3 tests/benchmarks/results_table.py`."
          % os.cpu_count())


if __name__ == "__main__":
    main()
