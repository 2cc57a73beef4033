#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): one Poisson solve of the projection, FFT against
GAMG and GAMG-preconditioned CG, on a 128^3 channel grid (periodic x and z,
walls in y), at 1 rank and at 2 split in x (the pencil path) and in y (the
layer path).

comparePoissonSolvers assembles laplacian(psi) = b (pseudo-random b, a
reference cell) and times each fvSolution entry over --repeat solves from a
zero initial guess, reporting the median; the script runs it --runs times
per rank count and reports the median of those medians, the ratios to the
FFT solve and the difference of each solution to the FFT one.

Usage (after '. etc/bashrc', on an otherwise idle machine):
    python3 tests/benchmarks/pressure_solver.py            # -> tests/results/pressure-solver.json
    python3 tests/benchmarks/pressure_solver.py --quick    # 32^3, to tests/work/benchmarks/
"""
import argparse
import datetime
import os
import re
import shutil
import statistics
import subprocess

from testlib import foamcase as fc  # noqa: E402
from testlib.benchutil import fig, git_commit, machine, write_json  # noqa: E402

TOL = 1e-6
ENTRIES = {
    "FFT": "solver FFT; tolerance %g; relTol 0;" % TOL,
    "GAMG": "solver GAMG; smoother GaussSeidel; tolerance %g; relTol 0; maxIter 1000;" % TOL,
    "GAMGPCG": "solver PCG; preconditioner { preconditioner GAMG; smoother GaussSeidel; } "
               "tolerance %g; relTol 0; maxIter 1000;" % TOL,
}
PATTERN = (r"solver (\S+) seconds/solve (\S+) ns/cell (\S+) iterations (\S+) "
           r"finalResidual (\S+)")




def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    N = 32 if args.quick else 128
    n, L = (N, N, N), (1.0, 1.0, 1.0)
    cells = N ** 3
    root = os.path.join(fc.WORK, "benchmarks", "pressure-solver%s" % ("-quick" if args.quick else ""))
    shutil.rmtree(root, ignore_errors=True)
    patches = fc.channel_patches()
    base = os.path.join(root, "np1")
    os.makedirs(base)
    fc.write(base, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(base, "system/controlDict", fc.control_dict(1, 1))
    fc.write(base, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(base, "system/fvSolution", "solvers\n{\n%s\n}\n" % "\n".join(
        "    %s { %s }" % kv for kv in ENTRIES.items()))
    fc.run(base, ["blockMesh"], "blockMesh")
    par = os.path.join(root, "np2")
    shutil.copytree(base, par)
    fc.write(par, "system/decomposeParDict",
             "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
    fc.run(par, ["decomposePar"], "decomposePar")
    pary = os.path.join(root, "np2-y")
    shutil.copytree(base, pary)
    fc.write(pary, "system/decomposeParDict",
             "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n")
    fc.run(pary, ["decomposePar"], "decomposePar")

    solvers = "(%s)" % " ".join(ENTRIES)
    load_before = os.getloadavg()
    results = {}
    for ranks, case, label in ((1, base, "1 ranks"), (2, par, "2 ranks"),
                               (2, pary, "2 ranks, split in y")):
        per = {e: [] for e in ENTRIES}
        info = {}
        for r in range(args.runs):
            proc = fc.run(case, ["comparePoissonSolvers", "-solvers", solvers,
                                 "-repeat", str(args.repeat)], "compare.%d" % r, np=ranks)
            for m in re.finditer(PATTERN, proc.stdout):
                per[m.group(1)].append(float(m.group(2)))
                info[m.group(1)] = (int(m.group(4)), float(m.group(5)))
            diffs = dict(re.findall(r"difference (\S+) FFT (\S+)", proc.stdout))
            print("  %s, run %d: %s" % (label, r + 1, "  ".join(
                "%s %.4f s" % (e, per[e][-1]) for e in ENTRIES)), flush=True)
        med = {e: statistics.median(v) for e, v in per.items()}
        results[label] = {
            e: {
                "time per solve": {"value": med[e], "unit": "s"},
                "time per cell": {"value": 1e9 * med[e] / cells, "unit": "ns"},
                "runs (median of %d solves each)" % args.repeat: {"value": per[e], "unit": "s"},
                "iterations": {"value": info[e][0], "unit": "1"},
                "final residual (normalised)": {"value": info[e][1], "unit": "1"},
                "max difference to FFT / max |FFT|": {
                    "value": float(diffs[e]) if e in diffs else 0.0, "unit": "1"},
                "ratio to FFT (time)": {"value": med[e] / med["FFT"], "unit": "1"},
            } for e in ENTRIES
        }
    report = {
        "benchmark": "pressure solver: FFT vs GAMG vs GAMG-preconditioned CG",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(load_before),
        "project commit": git_commit(),
        "case": {"mesh": list(n), "cells": cells, "domain": list(L),
                 "boundaries": "cyclic x and z, zeroGradient walls in y, reference cell 0",
                 "decompositions": "2 ranks: simple (2 1 1); 2 ranks, split in y: (1 2 1)",
                 "right-hand side": "pseudo-random, zero mean, function of the global cell index"},
        "solvers": ENTRIES,
        "timing": "clock around fvMatrix::solve from a zero initial guess; median of "
                  "%d solves per run, median of %d runs" % (args.repeat, args.runs),
        "baseline": "GAMG (ratio GAMG/FFT is the speed-up of the FFT solve)",
        "results": results,
        "goal": "FFT at least 50x faster than GAMG",
    }
    out = (os.path.join(fc.WORK, "benchmarks", "pressure-solver-quick.json") if args.quick
           else os.path.join(fc.PROJECT, "tests", "results", "pressure-solver.json"))
    write_json(out, report)
    for ranks in results:
        r = results[ranks]
        print("%s: FFT %.1f ns/cell, GAMG %.1f (x%.0f), GAMG-PCG %.1f (x%.0f)" % (
            ranks, r["FFT"]["time per cell"]["value"], r["GAMG"]["time per cell"]["value"],
            r["GAMG"]["ratio to FFT (time)"]["value"], r["GAMGPCG"]["time per cell"]["value"],
            r["GAMGPCG"]["ratio to FFT (time)"]["value"]))
    print("written", out)


if __name__ == "__main__":
    main()
