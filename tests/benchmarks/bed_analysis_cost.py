# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of the bed analysis against a fluid step (a benchmark, not a test).

The LC1channel tutorial's grid (96 x 67 x 16, D/dx = 1.25) over a bed of
~14600 spheres (D = 1, staggered layers 0.75 D apart, 12 D high) written as
the particle state at time 0.  ibmDemFoam runs NSTEPS fixed steps with
bedInterface, particleFlux and bedFlowParameters, which analyse the start
time (U from the registry, as in any run) and then stop (timeEnd), each
logging its wall time; the seconds per step come from the ExecutionTime of
the last steps of the same run.  Run with writeFields yes and no (phi_p and
phi_pz written or not), REPEAT times each (medians), for the fluid alone
and with the immersed boundaries of the spheres active (the bed held
fixed: holdAll), whose step is the one a bed run takes.  The analysis runs at
write times (its default interval), so it adds analysis/(steps per write x
step) to a run: the report gives the steps per write for which that is 5%,
and the share at the tutorial's write interval.  Writes
tests/results/bed-analysis-cost.json.

    python3 tests/benchmarks/bed_analysis_cost.py
"""
import os
import re
import shutil
import statistics
import time

from testlib import bedcase as bc  # noqa: E402
from testlib import benchutil as bu  # noqa: E402
fc = bc.fc

NSTEPS, REPEAT = 40, 3
N, L = (96, 67, 16), (76.8, 53.6, 12.8)
TUTORIAL = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam", "LC1channel")


def set_entry(path, key, value):
    with open(path) as f:
        text = f.read()
    text = re.sub(r"^%s\s+[^;]*;" % key, "%s %s;" % (key, value), text, flags=re.M)
    with open(path, "w") as f:
        f.write(text)


def bed():
    out = []
    for j in range(16):
        off = 0.5 * (j % 2)
        for k in range(12):
            for i in range(76):
                out.append(dict(x=(i + 0.5 + off, 0.5 + 0.75 * j, k + 0.5 + off), d=1.0,
                                U=(0.01 * j, 0, 0)))
    return out


def functions(write_fields):
    common = ["timeEnd 0.1;"]
    return bc.functions({
        "bed": ("bedInterface", common + ["writeFields %s;" % write_fields]),
        "flux": ("particleFlux", common),
        "flow": ("bedFlowParameters", common + ["channel closed;", "D 1;"])})


def main():
    bu.options(__doc__)
    load = os.getloadavg()
    c = fc.new_case("bed-cost")
    fc.copy_tutorial(TUTORIAL, c)
    os.system("cp -r %s/0.orig %s/0" % (c, c))
    ctrl = os.path.join(c, "system", "controlDict")
    dt = 0.2
    set_entry(ctrl, "adjustTimeStep", "no")
    set_entry(ctrl, "deltaT", repr(dt))
    set_entry(ctrl, "endTime", repr(NSTEPS * dt))
    set_entry(ctrl, "writeInterval", repr(NSTEPS * dt))
    with open(ctrl) as f:
        text = f.read()
    fc.run(c, ["blockMesh"], "blockMesh")
    fc.run(c, ["setLaminarChannelFlow", "-mode", "0.1"], "setLaminarChannelFlow")
    fc.write(c, "constant/particlesProperties", bc.CLOUD)
    particles = bed()
    bc.write_state(c, particles, N, L)
    ibm = os.path.join(c, "constant", "immersedBoundaryProperties")
    configs = [(mode, wf) for mode in ("fluid", "ibm") for wf in ("no", "yes")]
    steps, costs = {m: [] for m in ("fluid", "ibm")}, {k: {} for k in configs}
    for r in range(REPEAT):
        for mode, wf in configs:
            if mode == "ibm":
                fc.write(c, "constant/immersedBoundaryProperties",
                         "active yes;\ncloud particles;\nkernel roma3;\nnPasses 2;\n"
                         "retraction 0.3;\n")
                fc.write(c, "constant/particlesProperties", bc.CLOUD + "holdAll yes;\n")
            elif os.path.exists(ibm):
                os.remove(ibm)
            os.system("rm -rf %s/postProcessing" % c)
            if fc.latest_time(c) != "0":
                shutil.rmtree(os.path.join(c, fc.latest_time(c)))
            with open(ctrl, "w") as f:
                f.write(text + functions(wf))
            fc.run(c, ["nice", "-n", "10", "ibmDemFoam"], "ibmDemFoam")
            exe = fc.log_values(c, "ibmDemFoam", r"ExecutionTime = ([0-9.eE+-]+) s")
            # the last steps: the first ones and the final write left out
            steps[mode].append((exe[-2] - exe[9]) / (len(exe) - 11))
            for fo in ("bedInterface", "particleFlux", "bedFlowParameters"):
                t = fc.log_values(c, "ibmDemFoam", r"\n%s .*\(([0-9.eE+-]+) s\)" % fo)
                costs[(mode, wf)].setdefault(fo, []).append(t[0])
    tutorial_steps = 10 / dt     # the tutorial's writeInterval 10 at this deltaT
    figures = {}
    for mode in ("fluid", "ibm"):
        step = statistics.median(steps[mode])
        name = "fluid" if mode == "fluid" else "fluid + immersed boundaries"
        figures["step, %s" % name] = bu.fig(step, "s")
        for wf in ("no", "yes"):
            med = {fo: statistics.median(v) for fo, v in costs[(mode, wf)].items()}
            total = sum(med.values())
            tag = "%s, writeFields %s" % (name, wf)
            for fo, v in med.items():
                figures["%s, %s" % (fo, tag)] = bu.fig(v, "s")
            figures["analysis per write time, %s" % tag] = bu.fig(total, "s")
            figures["analysis in steps, %s" % tag] = bu.fig(total / step, "steps")
            figures["steps per write for 5%%, %s" % tag] = bu.fig(total / (0.05 * step),
                                                                  "steps")
            figures["added at the tutorial's write interval (%d steps), %s"
                    % (tutorial_steps, tag)] = bu.fig(100 * total / (tutorial_steps * step),
                                                      "%")
    report = {
        "name": "bed-analysis-cost",
        "what": "bedInterface + particleFlux + bedFlowParameters at one write time, in an"
                " ibmDemFoam run (cartesian operators, FFT), against its fluid step;"
                " LC1channel grid",
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "commit": bu.git_commit(),
        "machine": bu.machine(load),
        "cpu flags (vector)": sorted(f for f in bc.dc.cpu_flags()
                                     if f.startswith(("avx", "sse", "fma"))),
        "ranks": 1,
        "resolution": {"cells": list(N), "D/dx": 1.25, "particles": len(particles)},
        "figures": figures,
        "baseline": "the step (fluid alone; fluid + immersed boundaries of the fixed bed);"
                    " goal: at most 5% added at the default interval (write times)",
        "repetitions": REPEAT,
        "fluid steps per run": NSTEPS,
    }
    path = os.path.join(fc.PROJECT, "tests", "results", "bed-analysis-cost.json")
    bu.write_json(path, report)
    for k, v in figures.items():
        print("  %s: %.4g %s" % (k, v["value"], v["unit"]))


if __name__ == "__main__":
    main()
