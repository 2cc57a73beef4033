#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of a coupled step, by part: the bed of tests/validation/fixedBed
(188 spheres at D/dx = 10 in 64 x 174 x 64 cells, LC1's ratio of markers to
cells) released under the LC1 flow (mode coupled), 1 and 2 ranks (split in
x), the step time split into fluid, immersed-boundary forcing, particle
equations (the fluid inside the free spheres, their forces) and DEM, with the
inner fluid integrated (default) and rigid (innerFluid rigid); medians of
repeated runs, with the fixed bed (mode fixedBed) of the same case as the
baseline in the same invocation.  Writes tests/results/coupled-step.json.

    python3 tests/benchmarks/coupled_step.py [--steps 30] [--repeat 3]
"""
import os
import statistics
import time

HERE = os.path.dirname(os.path.abspath(__file__))
from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402
from ibm import options, clean  # noqa: E402

n = (64, 174, 64)
FLUID = ic.STEP_PARTS[:5] + ic.STEP_PARTS[8:]     # the time-step control counts as fluid


def run(case, mode, ranks):
    clean(case)
    ibm = os.path.join(case, "constant", "immersedBoundaryProperties")
    text = open(ibm).read().replace("innerFluid rigid;\n", "")
    with open(ibm, "w") as f:
        f.write(text + ("innerFluid rigid;\n" if mode.endswith("rigid") else ""))
    fc.write(case, "constant/couplingProperties", "mode %s;\n" % mode.split(",")[0])
    if ranks > 1:
        fc.run(case, ["decomposePar", "-force", "-time", "0"], "decomposePar")
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=ranks)
    parts, ns = ic.step_parts(case)
    rec = {"fluid": sum(parts.get(p, 0) for p in FLUID),
           "immersed-boundary forcing": parts.get("immersed-boundary forcing", 0),
           "particle equations": parts.get("particle equations", 0),
           "DEM": parts.get("DEM", 0)}
    rec["step"] = sum(rec.values())
    rec["ns per cell-step"] = ns
    return rec


def main():
    opt = options(__doc__)
    steps, repeat = opt.steps, opt.repeat
    load = os.getloadavg()
    case, info, L = ic.fixed_bed_case("benchmark-coupled", n, 1.0, 188, steps=steps,
                                      decomposition=(2, 1, 1))
    ic.release_bed(case)
    recs = {}
    for rep in range(repeat):
        for ranks in (1, 2):
            for mode in ("fixedBed", "coupled", "coupled, innerFluid rigid"):
                r = run(case, mode, ranks)
                recs.setdefault((mode, ranks), []).append(r)
                print(mode, ranks, "rank(s):", r, flush=True)
    markers = int(fc.log_values(case, "ibmDemFoam", r"Immersed boundaries: (\d+) markers")[-1])
    results = []
    for (mode, ranks), rs in recs.items():
        med = {k: statistics.median(r[k] for r in rs) for k in rs[0]}
        base = statistics.median(r["step"] for r in recs[("fixedBed", ranks)])
        particles = med["immersed-boundary forcing"] + med["particle equations"] + med["DEM"]
        results.append({
            "mode": mode, "ranks": ranks,
            "step": benchutil.fig(med["step"], "s"),
            **{k: benchutil.fig(med[k], "s") for k in
               ("fluid", "immersed-boundary forcing", "particle equations", "DEM")},
            "immersed boundary + particle equations + DEM, share of the step":
                benchutil.fig(100 * particles / med["step"], "%"),
            "share goal": benchutil.fig(50, "%"), "share aim": benchutil.fig(30, "%"),
            "step against the fixed bed (baseline, same invocation)": med["step"] / base,
            "step per cell": benchutil.fig(med["ns per cell-step"], "ns per cell-step"),
            "repetitions": rs})
    out = {"name": "coupled-step",
           "what": "one coupled step of the released bed at D/dx = 10 (%d steps per run from the "
                   "release), by part (solver log: 'Timing of the time steps'); baseline: the "
                   "same bed held fixed (mode fixedBed)" % steps,
           "command": "python3 tests/benchmarks/coupled_step.py --steps %d --repeat %d"
                      % (steps, repeat),
           "grid": list(n), "markers": markers, "markers per cell": markers / (n[0] * n[1] * n[2]),
           "LC1 markers per cell": 79073 * 315 / (3072 * 768 * 128), "bed": info,
           "settings": "roma3, nPasses 2, retraction 0.3, virtualMass 1, volumeSamples 4, "
                       "explicit viscous terms, cartesian operators, RK3 convection fourthOrder "
                       "(the default), nSubSteps auto",
           "machine": benchutil.machine(load),
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "results": results}
    benchutil.write_json(os.path.join(HERE, "..", "results", "coupled-step.json"), out)
    print("wrote tests/results/coupled-step.json")


if __name__ == "__main__":
    main()
