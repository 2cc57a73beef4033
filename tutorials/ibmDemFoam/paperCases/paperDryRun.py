# SPDX-License-Identifier: GPL-3.0-or-later
"""The dry run of a paper case (paperCase dryRun SCALE [NP], Allrun -dryRun):
every stage's dictionaries written into dryRun/ as the stages write them in
the case, each read back by OpenFOAM (foamDictionary -expand: syntax and
includes), checked against each other, and a summary of the set-up (mesh,
decomposition, time steps, writes, disk and memory per rank) printed and
written to dryRun/summary.json.  Nothing is meshed or run; the case folder
itself is left as it is.  A problem stops it with a message naming the
dictionary, the keyword and what is allowed (exit 1).

Memory per rank: the peak resident memory of ibmDemFoam measured per cell
and per particle at D/dx 10 by tests/benchmarks/rank_memory.py
(tests/results/rank-memory.json), on 4 ranks split in x and z.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

# Peak resident memory M = base + perCell cells + perParticle particles [kB]
# at D/dx 10, tests/results/rank-memory.json: serial, and per rank on 4
# ranks split in x and z (the per-particle figure, the sphere with its
# markers and kernel weights, from the serial runs)
MEMORY_KB = {"serial": (59469, 898.1 / 1024, 105.6), "rank": (71284, 979.0 / 1024, 105.6)}
# written fields per cell (U, p, phi in ascii at writePrecision 17), and per
# particle (the cloud's fields), measured on a write of the reduced LC1
WRITE_BYTES_PER_CELL = 158
WRITE_BYTES_PER_PARTICLE = 1200
BED_ANALYSIS_STEPS = 35     # steps between writes for the analysis to cost <= 5% (src/bedAnalysis)

FILES = ("system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
         "system/decomposeParDict", "constant/immersedBoundaryProperties")


class Problem(Exception):
    pass


def foam_expand(folder, rel):
    """The dictionary folder/rel expanded by OpenFOAM (includes, macros)."""
    env = dict(os.environ, FOAM_CASE=os.path.abspath(folder))
    r = subprocess.run(["foamDictionary", "-expand", rel], cwd=folder, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode:
        msg = [l for l in r.stdout.splitlines() if l.strip() and not l.startswith(("|", "\\", "/*", "\\*"))]
        raise Problem("%s: OpenFOAM cannot read it: %s" % (rel, " ".join(msg[-6:])))
    return r.stdout


def entry(text, key, rel, pattern=r"(\S+)"):
    m = re.search(r"^\s*%s\s+%s\s*;" % (re.escape(key), pattern), text, re.M)
    if not m:
        raise Problem("%s: keyword '%s' missing" % (rel, key))
    return m.group(1)


def number(text, key, rel):
    v = entry(text, key, rel)
    try:
        return float(v)
    except ValueError:
        raise Problem("%s: %s '%s' is not a number" % (rel, key, v))


def substeps(c, dt):
    """nSubSteps auto of the DEM: 10 substeps per contact duration of the
    linear spring-dashpot (k_n 17000 W/D, restitution 0.3, m_eff = m/2)."""
    m = c.rho * math.pi / 6
    W = (c.rho - 1) * math.pi / 6 * c.g
    k = 17000 * W
    le = math.log(0.3)
    zeta = -le / math.sqrt(math.pi ** 2 + le ** 2)
    tc = math.pi / (math.sqrt(k / (m / 2)) * math.sqrt(1 - zeta ** 2))
    return max(1, math.ceil(10 * dt / tc)), tc


def decomposition(text, rel, cells, nprocs):
    """(ranks, method, n) of a decomposeParDict, checked for the FFT
    solver's and cartesianGrid's box decompositions."""
    N = int(number(text, "numberOfSubdomains", rel))
    method = entry(text, "method", rel)
    if method not in ("simple", "hierarchical"):
        raise Problem("%s: method %s: simple or hierarchical (the solvers need box decompositions "
                      "of the uniform grid; Debian's scotch is a stub)" % (rel, method))
    m = re.search(r"^\s*(?:coeffs|%sCoeffs)\s*\{[^}]*?\bn\s*\(\s*(\d+)\s+(\d+)\s+(\d+)\s*\)" % method,
                  text, re.M | re.S)
    if not m:
        raise Problem("%s: coeffs { n (nx ny nz); } missing (the boxes per direction)" % rel)
    n = [int(x) for x in m.groups()]
    if n[0] * n[1] * n[2] != N:
        raise Problem("%s: n (%d %d %d) makes %d boxes, numberOfSubdomains is %d: make them equal"
                      % (rel, n[0], n[1], n[2], n[0] * n[1] * n[2], N))
    if nprocs > 1 and N != nprocs:
        raise Problem("%s: numberOfSubdomains %d, -parallel %d: the same number" % (rel, N, nprocs))
    for d, (k, nc) in enumerate(zip(n, cells)):
        if k > nc:
            raise Problem("%s: n (%d %d %d): %d boxes in %s over %d cells; at most %d"
                          % (rel, n[0], n[1], n[2], k, "xyz"[d], nc, nc))
    return N, method, n


def gib(kind, cells, particles):
    base, perCell, perParticle = MEMORY_KB[kind]
    if base is None:
        return None
    return (base + perCell * cells + perParticle * particles) / 1024 ** 2


def run(c, nprocs):
    import paperCase as pc
    out = "dryRun"
    shutil.rmtree(out, ignore_errors=True)
    for rel in FILES + ("caseParameters",):
        os.makedirs(os.path.join(out, os.path.dirname(rel)), exist_ok=True)
        if not os.path.exists(rel):
            raise Problem("%s: missing in the case" % rel)
        shutil.copy(rel, os.path.join(out, rel))     # the files the links point at
    here = os.getcwd()
    os.chdir(out)
    try:
        return check(c, pc, nprocs)
    finally:
        os.chdir(here)


def check(c, pc, nprocs):
    summary = {"case": os.path.basename(os.path.dirname(os.getcwd())), "scale": c.scale,
               "-parallel": nprocs}
    # 1. mesh and bed case, as paperCase mesh writes them
    c.mesh()
    hbDesign = c.L[1] - c.hf
    c.write("constant/particlesProperties", c.particles(
        '    type file;\n    fileCoeffs { file "constant/particles.dat"; }   // not used: 0/ holds the bed'))
    text = foam_expand(".", "system/blockMeshDict")
    m = re.search(r"hex\s*\(([\d\s]+)\)\s*\(\s*(\d+)\s+(\d+)\s+(\d+)\s*\)", text)
    if not m or [int(x) for x in m.groups()[1:]] != c.n:
        raise Problem("system/blockMeshDict: its block %s is not the %d x %d x %d cells of L %s at "
                      "D/dx %d (system/geometry)" % (m.group(0) if m else "(none)", c.n[0], c.n[1],
                                                    c.n[2], c.L, c.res))
    verts = re.search(r"^vertices\s*\((.*?)\)\s*;", text, re.M | re.S)
    xs = [float(v) for v in re.findall(r"[-\d.eE+]+", verts.group(1))] if verts else []
    box = [max(xs[d::3]) - min(xs[d::3]) for d in range(3)] if len(xs) == 24 else None
    if box is None or any(abs(b - l) > 1e-9 * l for b, l in zip(box, c.L)):
        raise Problem("system/blockMeshDict: vertices span %s, caseParameters L is %s" % (box, c.L))
    bedText = foam_expand("bed", "system/blockMeshDict")
    bedCells = [int(x) for x in re.search(r"hex\s*\([\d\s]+\)\s*\(\s*(\d+)\s+(\d+)\s+(\d+)",
                                          bedText).groups()]
    if bedCells != c.bedCells():
        raise Problem("bed/system/blockMeshDict: %s cells, bed/system/geometry %s" % (bedCells, c.bedCells()))
    cells = c.n[0] * c.n[1] * c.n[2]
    summary["mesh"] = {"L [D]": c.L, "D/dx": c.res, "cells per direction": c.n, "cells": cells,
                       "bed mesh cells per direction": bedCells,
                       "top": "wall (closed channel)" if c.closed else "free slip (open channel)"}

    # 2. the bed: demFoam's dictionaries
    bed = foam_expand("bed", "system/controlDict")
    dtBed, endBed = number(bed, "deltaT", "bed/system/controlDict"), number(bed, "endTime", "bed/system/controlDict")
    wiBed = number(bed, "writeInterval", "bed/system/controlDict")
    for f in ("constant/particlesProperties",):
        foam_expand("bed", f)
    V = math.pi / 6
    top = min(c.L[1] - 1.0, c.N * V * (1 + c.h) ** 3 / (0.2 * c.L[0] * c.L[2]))
    if c.N * V > 0.55 * c.L[0] * c.L[2] * (c.L[1] - 1):
        raise Problem("caseParameters: nParticles %d do not settle into L_y %g D: the bed would be "
                      "%.3g D at solid fraction 0.55" % (c.N, c.L[1], c.N * V / (0.55 * c.L[0] * c.L[2])))
    if hbDesign <= 0:
        raise Problem("caseParameters: H %g D leaves no bed in L_y %g D" % (c.H, c.L[1]))
    nsBed, tc = substeps(c, dtBed)
    tg = 1 / c.ug
    summary["bed stage (demFoam)"] = {
        "particles": c.N, "placed at random up to y [D]": top,
        "placement solid fraction": c.N * V * (1 + c.h) ** 3 / (c.L[0] * c.L[2] * top),
        "design bed height h_b [D]": hbDesign,
        "design solid fraction below h_b": c.N * V / (c.L[0] * c.L[2] * hbDesign),
        "deltaT [D/u_g]": dtBed / tg, "endTime (upper bound) [D/u_g]": endBed / tg,
        "writeInterval [D/u_g]": wiBed / tg, "DEM substeps per step": nsBed,
        "contact duration [D/u_g]": tc / tg}

    # 3. the flow stages
    stages = []
    if c.spinUp > 0:
        stages.append("fixedBed")
    stages.append("coupled")
    fluid = {}
    notes = []
    for mode in stages:
        with open(os.devnull, "w") as null:
            saved, sys.stdout = sys.stdout, null
            try:
                c.stage(mode)
            finally:
                sys.stdout = saved
        shutil.copy("system/stage", "system/stage.%s" % mode)
        rel = "system/controlDict (stage %s)" % mode
        cd = foam_expand(".", "system/controlDict")
        for f in ("constant/immersedBoundaryProperties", "constant/couplingProperties",
                  "constant/transportProperties", "constant/drivingForceProperties",
                  "system/fvSchemes", "system/fvSolution"):
            foam_expand(".", f)
        if entry(cd, "writeControl", rel) != "adjustableRunTime":
            raise Problem("%s: writeControl %s: adjustableRunTime (writes at whole bulk units)"
                          % (rel, entry(cd, "writeControl", rel)))
        start = c.spinUp if mode == "coupled" else 0
        wi, endT = number(cd, "writeInterval", rel), number(cd, "endTime", rel)
        maxCo, maxDi = number(cd, "maxCo", rel), number(cd, "maxDi", rel)
        if not endT > start:
            raise Problem("%s: endTime %g: after the stage's start %g" % (rel, endT, start))
        if not 0 < wi <= endT - start:
            raise Problem("%s: writeInterval %g: in (0, %g] (the stage's length)" % (rel, wi, endT - start))
        uMax = 1.5 if c.closed else 1.4            # sum |u_d| of the flow, in u_b (paperReport)
        dt = min(maxCo * c.h / uMax, maxDi * c.h ** 2 / (3 * c.nu))
        steps = (endT - start) / dt
        perWrite = wi / dt
        if perWrite < BED_ANALYSIS_STEPS:
            notes.append("%s: writeInterval %g D/u_b is %.1f steps of %.4g: below %d the bed analysis "
                         "at each write costs more than 5%% of the run" % (rel, wi, perWrite, dt,
                                                                          BED_ANALYSIS_STEPS))
        ns, _ = substeps(c, dt)
        fluid[mode] = {"start [H/u_b]": start / c.H, "end [H/u_b]": endT / c.H,
                       "time step [D/u_b]": dt, "limited by": "diffusion number" if dt < maxCo * c.h / uMax
                       else "Courant number",
                       "Courant number": dt * uMax / c.h, "diffusion number": dt * 3 * c.nu / c.h ** 2,
                       "steps": steps, "DEM substeps per step": ns,
                       "writeInterval [H/u_b]": wi / c.H, "steps per write": perWrite,
                       "writes": (endT - start) / wi,
                       "first deltaT [D/u_b]": number(cd, "deltaT", rel)}
    summary["flow stages (ibmDemFoam)"] = fluid
    summary["physics"] = {"Re_b": c.Re_b, "H/D (design)": c.H, "Ga": c.Ga, "density ratio": c.rho,
                          "nu [D u_b]": c.nu, "u_g [u_b]": c.ug,
                          "Shields number (laminar, 3 Re_b/(2 (H/D)^2 Ga^2))":
                              3 * c.Re_b / (2 * c.H ** 2 * c.Ga ** 2) if c.closed else None}

    # 4. the decomposition: the cluster's (the full scale's, checked also
    # for a serial dry run), or the N x-slabs Allrun -parallel N writes
    rel = "system/decomposeParDict"
    dec = foam_expand(".", rel)
    serial = gib("serial", cells, c.N)
    if nprocs == 1 and c.scale != "full":
        summary["decomposition"] = {"ranks": 1, "memory of a serial run (Allrun without -parallel) [GiB]":
                                    serial}
        notes.append("%s is the full scale's, not checked for the %s grid (serial run)" % (rel, c.scale))
        return finish(summary, cells, c, notes)
    if nprocs > 1 and not re.search(r"^numberOfSubdomains\s+%d\s*;" % nprocs, dec, re.M):
        rel = "system/decomposeParDict.%d" % nprocs
        c.write(rel, "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d 1 1); }\n" % (nprocs, nprocs))
        dec = foam_expand(".", rel)
    N, method, n = decomposition(dec, rel, c.n, nprocs)
    boxCells = [int(math.ceil(nc / k)) for nc, k in zip(c.n, n)]
    perRank = boxCells[0] * boxCells[1] * boxCells[2]
    # the bed lies at the bottom: a column of boxes holds its share, the
    # lowest box of the column all of it when y is split
    particlesPerRank = int(math.ceil(c.N / (n[0] * n[2])))
    memory = gib("rank", perRank, particlesPerRank)
    summary["decomposition"] = {
        "dictionary": rel, "ranks": N, "method": method, "n": n,
        "box cells (largest)": boxCells, "cells per rank": perRank,
        "even": all(nc % k == 0 for nc, k in zip(c.n, n)),
        "particles per rank (largest, the bed's column)": particlesPerRank,
        "memory per rank [GiB] (tests/results/rank-memory.json)": memory,
        "memory of all ranks [GiB]": memory * N if memory else None,
        "memory of a serial run (Allrun without -parallel) [GiB]": serial}
    return finish(summary, cells, c, notes)


def finish(summary, cells, c, notes):
    writeBytes = cells * WRITE_BYTES_PER_CELL + c.N * WRITE_BYTES_PER_PARTICLE
    summary["disk"] = {"per write [GB]": writeBytes / 1e9,
                       "kept (purgeWrite 3) [GB]": 3 * writeBytes / 1e9,
                       "serial mesh tools (blockMesh, decomposePar, about 1-2 kB per cell) [GB of memory]":
                           [cells * 1e3 / 1e9, cells * 2e3 / 1e9]}
    summary["notes"] = notes
    with open("summary.json", "w") as f:
        json.dump(summary, f, indent=1)
    return summary


def show(s):
    m, b, d = s["mesh"], s["bed stage (demFoam)"], s["decomposition"]
    serial = d["memory of a serial run (Allrun without -parallel) [GiB]"]
    print("dry run of %s (%s): every stage's dictionaries written to dryRun/, read back and consistent"
          % (s["case"], s["scale"]))
    print("  mesh: %s D at D/dx %d: %d x %d x %d = %.4g cells (the bed's mesh %d x %d x %d)"
          % (" x ".join("%g" % l for l in m["L [D]"]), m["D/dx"], *m["cells per direction"], m["cells"],
             *m["bed mesh cells per direction"]))
    print("  bed: %d particles placed up to y = %.4g D, design h_b %.4g D (solid fraction %.3f); "
          "deltaT %.3g D/u_g in %d substeps, up to %.4g D/u_g"
          % (b["particles"], b["placed at random up to y [D]"], b["design bed height h_b [D]"],
             b["design solid fraction below h_b"], b["deltaT [D/u_g]"], b["DEM substeps per step"],
             b["endTime (upper bound) [D/u_g]"]))
    for mode, f in s["flow stages (ibmDemFoam)"].items():
        print("  %s: t = %g to %g H/u_b, dt %.4g D/u_b (%s; Co %.2f, Di %.2f), %.4g steps, %d DEM "
              "substeps per step, a write every %g H/u_b (%.0f steps), %.0f writes"
              % (mode, f["start [H/u_b]"], f["end [H/u_b]"], f["time step [D/u_b]"], f["limited by"],
                 f["Courant number"], f["diffusion number"], f["steps"], f["DEM substeps per step"],
                 f["writeInterval [H/u_b]"], f["steps per write"], f["writes"]))
    if d["ranks"] == 1:
        print("  serial run: %.3g GiB (tests/results/rank-memory.json)" % serial)
    else:
        mem = d["memory per rank [GiB] (tests/results/rank-memory.json)"]
        print("  decomposition (%s): %d ranks, %s (%d %d %d), boxes of %d x %d x %d = %d cells%s, up to %d "
              "particles per rank%s"
              % (d["dictionary"], d["ranks"], d["method"], *d["n"], *d["box cells (largest)"],
                 d["cells per rank"], "" if d["even"] else " (uneven: some boxes a cell smaller)",
                 d["particles per rank (largest, the bed's column)"],
                 ": %.2f GiB per rank, %.0f GiB in all" % (mem, d["memory of all ranks [GiB]"]) if mem else ""))
        if nprocs_of(s) == 1:
            print("  serial run (no -parallel): %.3g GiB; -parallel %d uses the decomposition above"
                  % (serial, d["ranks"]))
    print("  disk: %.3g GB per write, %.3g GB kept; blockMesh and decomposePar run serially and need "
          "%.3g-%.3g GB" % (s["disk"]["per write [GB]"], s["disk"]["kept (purgeWrite 3) [GB]"],
                           *s["disk"]["serial mesh tools (blockMesh, decomposePar, about 1-2 kB per cell) [GB of memory]"]))
    for n in s["notes"]:
        print("  note: " + n)
    print("Summary: dryRun/summary.json")


def nprocs_of(s):
    return s["-parallel"]


def main(c, nprocs):
    try:
        show(run(c, nprocs))
    except Problem as e:
        sys.exit("paperCase dryRun: %s" % e)
