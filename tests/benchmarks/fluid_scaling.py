#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): the cartesian fluid step of ibmDemFoam on 1 and 2
ranks, both viscous schemes, at 128x64x64 and at a large grid, with the
2-rank runs decomposed in x (simple (2 1 1)) and in y ((1 2 1)).

The case is fluid_baseline.py's laminar channel (4h x 2h x 2h, Re_b 100,
the same initial field), with the time step scaled with h^2 so that the
diffusion number nu dt sum(1/h^2) stays 0.31 (explicit viscous terms are
stable below 0.6); the cost of a step does not depend on dt (direct solves).

Timing: the solver's own progress clock (wall time of each interval of
PROGRESS steps of the time loop), the first interval dropped (warm-up: the
first touches of the work arrays); per repetition the steps over the wall
time of the later intervals, median over the repetitions; runs interleaved
by repetition and configuration (start-up, reading and decomposing the
mesh, which swamped the long-minus-short runs of earlier versions at
4.2 M cells, is not counted).  The memory bandwidth of one core and of the
two cores together (stream triad, tests/benchmarks/fluidStream.c) is
measured in the same invocation: a step bound by memory bandwidth cannot
reach a 2-rank efficiency above their ratio over two.  The
baseline of each 2-rank figure is the 1-rank run of the same grid and scheme
in the same invocation: speed-up t1/t2 and parallel efficiency t1/(2 t2).
Recorded as well, from the long runs' logs: ibmDemFoam's own section times
per step and poissonFFT's part times per solve (DebugSwitches poissonFFT 1:
box <-> slab moves, FFTs, slab <-> column transposes, tridiagonal solves),
and the largest resident memory of one solver process.

Usage (after '. etc/bashrc', on an otherwise idle machine):
    python3 tests/benchmarks/fluid_scaling.py     # -> tests/results/fluid-scaling.json
    python3 tests/benchmarks/fluid_scaling.py --quick   # 32x16x16 and 64x32x32, to
        # tests/work/benchmarks/fluid-scaling-quick.json
    python3 tests/benchmarks/fluid_scaling.py --large   # 384x192x192 (14.2 M cells),
        # both schemes, 1 rank and 2 split in x and in y
        # -> tests/results/fluid-scaling-large.json
    python3 tests/benchmarks/fluid_scaling.py --large-explicit   # the same grid,
        # explicit, 1 rank and 2 split in y, 3 repetitions
        # -> tests/results/fluid-scaling-large-explicit.json
"""
import argparse
import datetime
import os
import re
import resource
import shutil
import statistics
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import foamcase as fc  # noqa: E402
import fluid_baseline as fb  # noqa: E402
from testlib.benchutil import fig, git_commit, machine, write_json  # noqa: E402

FULL = {"sizes": ((128, 64, 64), (256, 128, 128)), "steps": (30, 20), "reps": 3}
QUICK = {"sizes": ((32, 16, 16), (64, 32, 32)), "steps": (20, 20), "reps": 2}
# --large: one grid of 14.2 M cells near the memory limit (about 15 GiB in
# one process of the machine's 24), both schemes, 1 rank and 2 split in x
# and in y
LARGE = {"sizes": ((384, 192, 192),), "steps": (15,), "reps": 2}
PROGRESS = 5                                     # steps per progress interval
VARIANTS = ("ibmDemFoam", "ibmDemFoam explicit")
CONFIGS = ((1, "x"), (2, "x"), (2, "y"))        # (ranks, decomposition)
DT_128 = 0.01                                    # fluid_baseline's dt at h = 1/32
FFT_RE = re.compile(r"poissonFFT: wall time per solve over (\d+) solves \(rank 0\):(.*)$", re.M)
FFT_PART_RE = re.compile(r"\s*([A-Za-z<> -]+?) ([0-9.e+-]+) ms")


def fft_parts(log):
    """poissonFFT's part times per solve on rank 0 (ms), from the log."""
    with open(log) as f:
        m = FFT_RE.search(f.read())
    if not m:
        return {}
    out = {"solves": int(m.group(1))}
    for name, v in FFT_PART_RE.findall(m.group(2)):
        out[name.strip()] = fig(float(v), "ms per solve")
    return out


def prepare(n, steps):
    """Cases of each variant and configuration from one mesh and one 0/U."""
    tag = "fluid-scaling-%dx%dx%d" % n
    fb.SOLVERS = VARIANTS
    fb.DECOMPOSITION = "x"
    root, cases = fb.prepare(tag, n, (1, 2))
    out = {}
    for v in VARIANTS:
        out[(v, 1, "x")] = cases[(v, 1)]
        out[(v, 2, "x")] = cases[(v, 2)]
        if (2, "y") not in CONFIGS:
            continue
        ycase = cases[(v, 2)] + "-y"
        shutil.rmtree(ycase, ignore_errors=True)
        os.makedirs(ycase)
        for d in ("constant", "system", "0"):
            shutil.copytree(os.path.join(cases[(v, 1)], d), os.path.join(ycase, d))
        fb.DECOMPOSITION = "y"
        fc.write(ycase, "system/decomposeParDict", fb.decompose_dict(2))
        fb.DECOMPOSITION = "x"
        fc.run(ycase, ["decomposePar", "-force"], "decomposePar")
        out[(v, 2, "y")] = ycase
    return root, out


def control(variant, steps):
    return (fb.control_dict(variant, steps).replace(
        "progressInterval 100000000;", "progressInterval %d;" % PROGRESS)
        + "DebugSwitches { poissonFFT 1; }\n")


PROGRESS_RE = re.compile(r"^Progress: t = \S+\s+(\S+) steps/s", re.M)


def steady_time_per_step(log):
    """Wall seconds per step over the progress intervals after the first."""
    with open(log) as f:
        rates = [float(r) for r in PROGRESS_RE.findall(f.read())]
    if len(rates) < 2:
        raise RuntimeError("%s: fewer than two progress intervals" % log)
    later = rates[1:]
    return sum(PROGRESS / r for r in later) / (len(later) * PROGRESS)


def memory_bandwidth():
    """Stream triad of one core, and of two copies at once (GB/s)."""
    exe = os.path.join(fb.BENCH_WORK, "fluidStream")
    os.makedirs(fb.BENCH_WORK, exist_ok=True)
    subprocess.check_call(["gcc", "-O3", os.path.join(HERE, "fluidStream.c"), "-o", exe])
    probe = {k: re.compile(r"%s ([0-9.]+)" % k) for k in ("triad", "latency", "compute")}

    def parse(text):
        return {k: float(r.search(text).group(1)) for k, r in probe.items()}
    one = parse(subprocess.check_output([exe], text=True))
    procs = [subprocess.Popen([exe], stdout=subprocess.PIPE, text=True) for _ in range(2)]
    both = [parse(p.communicate()[0]) for p in procs]
    triad2 = sum(b["triad"] for b in both)
    lat2, comp2 = [max(b[k] for b in both) for k in ("latency", "compute")]
    return {"stream triad, one core": fig(one["triad"], "GB/s"),
            "stream triad, two copies at once (sum)": fig(triad2, "GB/s"),
            "two cores / one core": fig(triad2 / one["triad"], "1"),
            "2-rank efficiency bound of a bandwidth-bound step": fig(triad2 / one["triad"] / 2, "1"),
            # the slower of two copies over one alone
            "dependent-load latency over 256 MiB, one core": fig(one["latency"], "ns"),
            "2-rank efficiency bound of a latency-bound step": fig(one["latency"] / lat2, "1"),
            "2-rank efficiency bound of a compute-bound step": fig(one["compute"] / comp2, "1")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--large", action="store_true",
                    help="384x192x192, both schemes, 1 rank and 2 split in x and in y "
                         "-> tests/results/fluid-scaling-large.json")
    ap.add_argument("--large-explicit", action="store_true",
                    help="384x192x192, explicit, 1 rank and 2 split in y, 3 repetitions "
                         "-> tests/results/fluid-scaling-large-explicit.json")
    ap.add_argument("--reps", type=int)
    args = ap.parse_args()
    global VARIANTS, CONFIGS
    cfg = dict(QUICK if args.quick else LARGE if args.large or args.large_explicit else FULL)
    if args.large_explicit:
        VARIANTS, CONFIGS = ("ibmDemFoam explicit",), ((1, "x"), (2, "y"))
        cfg["reps"] = 3
    if args.reps:
        cfg["reps"] = args.reps
    full = cfg == FULL
    fb.IBM_OPERATORS, fb.IBM_P_SOLVER = "cartesian", "FFT"
    out_path = (os.path.join(fb.RESULTS, "fluid-scaling.json") if full else
                os.path.join(fb.RESULTS, "fluid-scaling-large-explicit.json")
                if args.large_explicit and not args.reps else
                os.path.join(fb.RESULTS, "fluid-scaling-large.json")
                if args.large and cfg == LARGE else
                os.path.join(fb.BENCH_WORK, "fluid-scaling-%s.json"
                             % ("quick" if args.quick else "custom")))
    t_start = time.monotonic()
    load_before = os.getloadavg()
    bandwidth = [memory_bandwidth()]
    print("memory bandwidth: %s" % {k: v["value"] for k, v in bandwidth[0].items()}, flush=True)
    grids = []
    for n, steps in zip(cfg["sizes"], cfg["steps"]):
        cells = n[0] * n[1] * n[2]
        fb.DT = DT_128 * (32.0 / (n[1] / fb.DOMAIN[1])) ** 2
        print("grid %dx%dx%d (%d cells), dt %g, Di %.3f, %d steps"
              % (n + (cells, fb.DT, fb.diffusion_number(n), steps)), flush=True)
        root, cases = prepare(n, steps)
        est, sections, parts = {}, {}, {}
        for rep in range(1, cfg["reps"] + 1):
            for v in VARIANTS:
                for ranks, dec in CONFIGS:
                    key = (v, ranks, dec)
                    case = cases[key]
                    _, log = fb.timed_run(case, v, ranks, steps, "run.%d" % rep,
                                          control(v, steps))
                    est.setdefault(key, []).append(steady_time_per_step(log))
                    sections.setdefault(key, []).append(fb.section_times(log))
                    parts.setdefault(key, []).append(fft_parts(log))
                    print("  rep %d %-20s %d rank(s) %s: %.4f s/step"
                          % (rep, v, ranks, dec, est[key][-1]), flush=True)
        res = {}
        for (v, ranks, dec), e in est.items():
            med = statistics.median(e)
            entry = {
                "time per step": fig(med, "s"),
                "best time per step (least disturbed repetition)": fig(min(e), "s"),
                "per repetition": fig(e, "s per step"),
                "time per cell-step": fig(1e9 * med / cells, "ns"),
                "stage sections (median over repetitions)": {
                    k: fig(statistics.median(r[k]["value"] for r in sections[(v, ranks, dec)]),
                           "s per step") for k in sections[(v, ranks, dec)][0]},
                "poissonFFT parts, rank 0 (last repetition)": parts[(v, ranks, dec)][-1],
            }
            if ranks > 1:
                t1 = statistics.median(est[(v, 1, "x")])
                entry["speed-up over 1 rank"] = fig(t1 / med, "1")
                entry["parallel efficiency"] = fig(t1 / med / ranks, "1")
                entry["parallel efficiency of the best repetitions"] = fig(
                    min(est[(v, 1, "x")]) / min(e) / ranks, "1")
            label = "1 rank" if ranks == 1 else "%d ranks, split in %s" % (ranks, dec)
            res.setdefault(v, {})[label] = entry
        for v in VARIANTS:
            print("  %s: 1 rank %.1f ns/cell-step;" % (
                v, res[v]["1 rank"]["time per cell-step"]["value"]) + "".join(
                " 2 ranks %s %.1f (eff %.2f)" % (
                    d, res[v]["2 ranks, split in " + d]["time per cell-step"]["value"],
                    res[v]["2 ranks, split in " + d]["parallel efficiency"]["value"])
                for r, d in CONFIGS if r == 2), flush=True)
        grids.append({
            "cells": list(n), "total cells": cells,
            "deltaT": fig(fb.DT, "s"),
            "diffusion number nu dt sum(1/h^2)": fig(fb.diffusion_number(n), "1"),
            "steps per run (the first of %d-step progress intervals not timed)" % PROGRESS:
                steps,
            "largest resident memory of one solver process so far": fig(
                resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 2 ** 20, "GiB"),
            "results": res,
            "work folder": os.path.relpath(root, fc.PROJECT),
        })
    report = {
        "benchmark": "fluid-scaling: ibmDemFoam cartesian fluid step, 1 and 2 ranks, "
                     "Crank-Nicolson and explicit viscous terms",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(load_before),
        "memory of the machine": fig(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
                                     / 2 ** 30, "GiB"),
        "project commit": git_commit(),
        "case": "fluid_baseline.py's laminar channel (4h x 2h x 2h, nu 0.01, U_b 1, the same "
                "initial field), constantFlowRate, FFT Poisson and Helmholtz solves, "
                "no fields written",
        "timing method": " ".join(__doc__.split("\n\n")[2].split()),
        "baseline": "the 1-rank run of the same grid and scheme (speed-up, efficiency)",
        "memory bandwidth (start, end of the invocation)": bandwidth + [memory_bandwidth()],
        "grids": grids,
        "benchmark wall time": fig(round(time.monotonic() - t_start, 1), "s"),
    }
    write_json(out_path, report)
    print("written %s" % os.path.relpath(out_path, fc.PROJECT))


if __name__ == "__main__":
    main()
