#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Benchmark (not a test): poissonFFT's slab -> column exchange against
FFTW-MPI's distributed transpose (Debian's libfftw3-mpi-dev), on 1 and 2
ranks, at the spectra of the 128x64x64 and 256x128x128 grids.

Builds fftwMpiTranspose.c (beside this script) with mpicc, runs it --runs
times per rank count and grid (each run: the median over --repeat
exchanges of the slowest rank), and writes the median of those medians and
the ratio FFTW-MPI / ours.  Every value is checked to land in the same
place by both methods (the program exits non-zero otherwise).  On 1 rank
poissonFFT does no exchange at all (its spectrum is already in column
order); the 1-rank figures are the cost of the same copy / local transpose.

Usage (after '. etc/bashrc'; needs libfftw3-mpi-dev):
    python3 tests/benchmarks/fluid_fftw_mpi.py     # -> tests/results/fluid-fftw-mpi.json
"""
import argparse
import datetime
import os
import re
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib.benchutil import PROJECT, fig, git_commit, machine, write_json  # noqa: E402
from testlib.foamcase import project_path as project_relative  # noqa: E402

GRIDS = ((128, 64, 64), (256, 128, 128))
LINE = re.compile(r"method (\w+) median (\S+) best (\S+) s")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=21)
    args = ap.parse_args()
    if not os.path.exists("/usr/include/fftw3-mpi.h"):
        sys.exit("fftw3-mpi.h missing: apt-get install libfftw3-mpi-dev")
    work = os.path.join(PROJECT, "tests", "work", "benchmarks", "fluid-fftw-mpi")
    os.makedirs(work, exist_ok=True)
    exe = os.path.join(work, "fftwMpiTranspose")
    subprocess.check_call(["mpicc", "-O2", os.path.join(HERE, "fftwMpiTranspose.c"),
                           "-o", exe, "-lfftw3_mpi", "-lfftw3", "-lm"])
    load_before = os.getloadavg()
    results = []
    for n in GRIDS:
        for ranks in (1, 2):
            per = {"ours": [], "fftw": []}
            header = ""
            for _ in range(args.runs):
                cmd = ([exe] if ranks == 1 else
                       ["mpirun", "-np", str(ranks), exe]) + [str(v) for v in n] + [
                           str(args.repeat)]
                out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True).stdout
                header = out.splitlines()[0]
                for m in LINE.finditer(out):
                    per[m.group(1)].append(float(m.group(2)))
            med = {k: statistics.median(v) for k, v in per.items()}
            results.append({
                "grid": list(n), "ranks": ranks, "program says": header,
                "poissonFFT's exchange (ours)": fig(med["ours"], "s per exchange"),
                "FFTW-MPI transpose": fig(med["fftw"], "s per exchange"),
                "per run, ours": fig(per["ours"], "s"), "per run, FFTW-MPI": fig(per["fftw"], "s"),
                "ratio FFTW-MPI / ours": fig(med["fftw"] / med["ours"], "1 (> 1: ours faster)"),
            })
            print("%dx%dx%d, %d rank(s): ours %.3f ms, FFTW-MPI %.3f ms (ratio %.2f)"
                  % (n + (ranks, 1e3 * med["ours"], 1e3 * med["fftw"],
                          med["fftw"] / med["ours"])), flush=True)
    write_json(os.path.join(PROJECT, "tests", "results", "fluid-fftw-mpi.json"), {
        "benchmark": "slab -> column exchange of the FFT solver: poissonFFT's own "
                     "(MPI_Alltoallv of packed rows) vs FFTW-MPI's transpose",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(load_before),
        "project commit": git_commit(),
        "FFTW": "Debian libfftw3-mpi-dev 3.3.10, fftw_mpi_plan_many_transpose, FFTW_MEASURE, "
                "default blocks; mpicc -O2",
        "data": "Ny rows of Nz (Nx/2 + 1) complex values (the spectrum of the x-z planes), "
                "from y-slabs to wavenumber columns",
        "timing": "per run the median over %d exchanges of the slowest rank; median over "
                  "%d runs" % (args.repeat, args.runs),
        "baseline": "ours (poissonFFT's exchange)",
        "results": results,
        "mpicc": project_relative(shutil.which("mpicc")),
    })


if __name__ == "__main__":
    main()
