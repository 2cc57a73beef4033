#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The memory of an ibmDemFoam rank per cell and per particle, for the
paper cases' dry run (tutorials/ibmDemFoam/paperCases/paperCase dryRun).

Short coupled runs (the paper cases' set-up: LC1's parameters, D/dx 10,
explicit viscous terms, FFT solves, roma3 forcing of 2 passes) on the
reduced LC1 box and one twice as high, with 40 or 180 spheres on a lattice
in the lower part, serial and on 4 ranks (decomposition (2 1 2): split in
x and z as the clusters' decompositions); the peak resident memory
(VmHWM) of each rank.  Fits

    serial:   M = M0 + a cells + b particles          (3 runs, exact)
    per rank: M = M0p + ap cells/rank + b particles/rank   (2 runs)

and writes tests/results/rank-memory.json.

    nice -n 5 python3 tests/benchmarks/rank_memory.py [--steps N] [--reuse]

--reuse keeps the runs already done in tests/work/rankMemory.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time

from testlib import foamcase as fc  # noqa: E402
from testlib import bedcase as bc  # noqa: E402
from testlib import benchutil  # noqa: E402

WORK = os.path.join(fc.WORK, "rankMemory")
TUTORIAL = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam")
PAPER = os.path.join(WORK, "paperCases", "paperCase")
RESULT = os.path.join(fc.PROJECT, "tests", "results", "rank-memory.json")


def lattice(layers, L):
    """Spheres of D 1 at 1.28 x 1.2 x 1.2 D spacing, layers from y = 0.6."""
    nx, nz = int(L[0] / 1.28), int(L[2] / 1.2)
    return [{"x": ((i + 0.5) * L[0] / nx, 0.6 + 1.2 * j, (k + 0.5) * L[2] / nz), "d": 1.0}
            for j in range(layers) for k in range(nz) for i in range(nx)]


def make(name, Ly, layers, steps, ranks):
    case = os.path.join(WORK, name)
    fc.copy_tutorial(os.path.join(TUTORIAL, "LC1"), case)
    L = (6.4, Ly, 4.8)
    p = open(os.path.join(case, "caseParameters")).read()
    p = re.sub(r"(reduced\s*\{[^}]*?L\s+)\([^)]*\)", r"\g<1>(%g %g %g)" % L, p)
    open(os.path.join(case, "caseParameters"), "w").write(p)
    for cmd in ([PAPER, "mesh", "reduced"], [PAPER, "stage", "reduced", "coupled"], ["blockMesh"]):
        fc.run(case, cmd, os.path.basename(cmd[0]) + "-" + cmd[1] if len(cmd) > 1 else cmd[0])
    n = [int(round(l * 10)) for l in L]
    particles = lattice(layers, L)
    bc.write_state(case, particles, n, L)
    fc.run(case, [PAPER, "flow", "reduced"], "paperCase-flow")
    # a few steps, one write at the end
    stage = open(os.path.join(case, "system", "stage")).read()
    dt = float(re.search(r"^deltaT (\S+);", stage, re.M).group(1))
    end = steps * 4 * dt   # the first step is a quarter of the limit
    stage = re.sub(r"^endTime .*$", "endTime %.17g;" % end, stage, flags=re.M)
    stage = re.sub(r"^writeInterval .*$", "writeInterval %.17g;" % end, stage, flags=re.M)
    open(os.path.join(case, "system", "stage"), "w").write(stage)
    if ranks > 1:
        fc.write(case, "system/decomposeParDict",
                 "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (2 1 2); }\n" % ranks)
        fc.run(case, ["decomposePar", "-force"], "decomposePar")
        bc.write_decomposed_state(case, particles, L, (2, 1, 2))
    return case, n[0] * n[1] * n[2], len(particles)


def peak(case, ranks):
    """Run ibmDemFoam; the peak VmHWM of each rank (kB), read every 0.2 s."""
    cmd = ["ibmDemFoam"] if ranks == 1 else \
        ["mpirun", "--oversubscribe", "-np", str(ranks), "ibmDemFoam", "-parallel"]
    with open(os.path.join(case, "log.ibmDemFoam"), "w") as log:
        proc = subprocess.Popen(cmd, cwd=case, stdout=log, stderr=subprocess.STDOUT,
                                env=dict(os.environ, PWD=case))
        hwm = {}
        while proc.poll() is None:
            for pid in solver_pids(proc.pid):
                try:
                    for line in open("/proc/%d/status" % pid):
                        if line.startswith("VmHWM:"):
                            hwm[pid] = max(hwm.get(pid, 0), int(line.split()[1]))
                except OSError:
                    pass
            time.sleep(0.2)
    if proc.returncode:
        sys.exit("rank_memory: ibmDemFoam failed in %s" % case)
    return sorted(hwm.values())


def solver_pids(root):
    """ibmDemFoam processes below root (root itself when it is one)."""
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        try:
            name = open("/proc/%d/comm" % pid).read().strip()
            kids = open("/proc/%d/task/%d/children" % (pid, pid)).read().split()
        except OSError:
            continue
        if name == "ibmDemFoam":
            out.append(pid)
        todo += [int(k) for k in kids]
    return out


def solve3(rows):
    """(M0, a, b) from three rows (cells, particles, M)."""
    import fractions
    A = [[fractions.Fraction(1), fractions.Fraction(c), fractions.Fraction(p)] for c, p, _ in rows]
    y = [fractions.Fraction(m) for _, _, m in rows]
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    D = det(A)
    out = []
    for k in range(3):
        Ak = [row[:k] + [y[i]] + row[k + 1:] for i, row in enumerate(A)]
        out.append(float(det(Ak) / D))
    return out


def main():
    opt = benchutil.options(__doc__, ("--steps", int, 10, "steps per run"),
                            ("--reuse", bool, False, "keep the runs done in tests/work/rankMemory"))
    steps = opt.steps
    load0 = os.getloadavg()
    if not opt.reuse:
        shutil.rmtree(WORK, ignore_errors=True)
    fc.copy_tutorial(os.path.join(TUTORIAL, "paperCases"), os.path.join(WORK, "paperCases"))
    runs = {}
    for name, Ly, layers, ranks in (("low-40", 12.8, 2, 1), ("low-180", 12.8, 9, 1),
                                    ("high-40", 25.6, 2, 1), ("low-40-4ranks", 12.8, 2, 4),
                                    ("high-40-4ranks", 25.6, 2, 4)):
        done = os.path.join(WORK, name, "peak.json")
        if os.path.exists(done):
            runs[name] = json.load(open(done))
        else:
            case, cells, n = make(name, Ly, layers, steps, ranks)
            hwm = peak(case, ranks)
            runs[name] = {"cells": cells, "particles": n, "ranks": ranks,
                          "peak resident memory per rank [kB]": hwm}
            json.dump(runs[name], open(done, "w"))
        cells, n = runs[name]["cells"], runs[name]["particles"]
        hwm = runs[name]["peak resident memory per rank [kB]"]
        print("%s: %d cells, %d particles, %d ranks: VmHWM %s kB" % (name, cells, n, ranks, hwm))
    top = lambda r: max(r["peak resident memory per rank [kB]"])
    M0, a, b = solve3([(runs[k]["cells"], runs[k]["particles"], top(runs[k]))
                       for k in ("low-40", "low-180", "high-40")])
    lo, hi = runs["low-40-4ranks"], runs["high-40-4ranks"]
    ap = (top(hi) - top(lo)) / ((hi["cells"] - lo["cells"]) / 4)
    M0p = top(lo) - ap * lo["cells"] / 4 - b * lo["particles"] / 4
    fig = benchutil.fig
    out = {
        "benchmark": "rank-memory: peak resident memory (VmHWM) of ibmDemFoam per cell and per "
                     "particle, the paper cases' set-up (LC1's parameters, D/dx 10)",
        "command": "nice -n 5 python3 tests/benchmarks/rank_memory.py --steps %d" % steps,
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": benchutil.machine(load0),
        "steps per run": steps,
        "runs": runs,
        "serial fit M = M0 + a cells + b particles": {
            "M0": fig(M0, "kB"), "a": fig(a * 1024, "B per cell"), "b": fig(b, "kB per particle")},
        "per-rank fit (4 ranks, (2 1 2)) M = M0p + ap cells/rank + b particles/rank": {
            "M0p": fig(M0p, "kB"), "ap": fig(ap * 1024, "B per cell")},
        "what it leaves out": "buffers that grow with the rank count (MPI's own, the all-to-all "
                              "exchanges of the FFT solves at hundreds of ranks) and the "
                              "mesh tools (blockMesh, decomposePar: serial, 1-2 kB per cell)",
    }
    benchutil.write_json(RESULT, out)
    print(out["serial fit M = M0 + a cells + b particles"])
    print(out["per-rank fit (4 ranks, (2 1 2)) M = M0p + ap cells/rank + b particles/rank"])
    print("Written: %s" % fc.project_path(RESULT))


if __name__ == "__main__":
    main()
