#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Baseline benchmark (not a test): ibmDemFoam against Debian's pimpleFoam.

Both solvers run the same laminar periodic channel: the same uniform mesh,
viscosity, bulk velocity, initial field, fixed time step and number of steps
(so the same simulated time), with GAMG for the pressure at the same
tolerance.  Reported per solver and rank count (1 and 2): the median wall
time per step and per cell-step, the ratio pimpleFoam/ibmDemFoam and each
solver's parallel speed-up.

Timing: the wall clock of whole runs (time.monotonic around the solver or
mpirun process), a long run of N steps minus a short run of n steps from the
same initial state, divided by N - n.  Start-up (reading mesh and fields,
MPI start) and the first steps' one-off costs (GAMG agglomeration, addressing)
cancel; neither run writes fields.  Each repetition gives one such estimate
and the median over the repetitions is reported.  The runs are interleaved
(repetition, ranks, solver) so that a disturbance spreads over both solvers.

With --operators cartesian, ibmDemFoam runs with Crank-Nicolson viscous terms
("ibmDemFoam") and, as the case's diffusion number nu dt sum(1/h^2) = 0.31 is
below the explicit scheme's bound 0.6, with explicit ones ("ibmDemFoam
explicit": 3 direct solves per step instead of 12); the solver's own timing
of the stage sections is recorded as well.

Usage (after '. etc/bashrc', on an otherwise idle machine):
    python3 tests/benchmarks/fluid_baseline.py          # full: 128x64x64,
        # 1 and 2 ranks, 3 repetitions -> tests/results/fluid-baseline.json
    python3 tests/benchmarks/fluid_baseline.py --operators cartesian
        # the same -> tests/results/fluid-step.json
    python3 tests/benchmarks/fluid_baseline.py --operators cartesian --convection
        # and explicit viscous terms with RK3 convection fourthOrder
        # -> tests/results/fluid-step-convection.json
    python3 tests/benchmarks/fluid_baseline.py --quick  # 32x16x16, < 1 min
        # -> tests/work/benchmarks/fluid-baseline-quick.json
    python3 tests/benchmarks/fluid_baseline.py --setup-check
        # full mesh, 1 rank, 2 steps per solver: catches memory/setup problems
Other options (--steps, --short-steps, --reps, --ranks, --output, --viscous,
--decomposition) override the
configuration; any run that is not the full configuration writes its JSON
under tests/work/benchmarks/ only.  Work folders: tests/work/benchmarks/.
"""
import argparse
import datetime
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

from testlib import foamcase as fc  # noqa: E402
from testlib.benchutil import fig, git_commit, machine, write_json  # noqa: E402

BENCH_WORK = os.path.join(fc.WORK, "benchmarks")
RESULTS = os.path.join(fc.PROJECT, "tests", "results")

# Channel of half-height h = 1: walls at y = 0 and 2, periodic x and z.
DOMAIN = (4.0, 2.0, 2.0)            # Lx x Ly x Lz = 4h x 2h x 2h
H = 1.0
UB = 1.0                            # bulk velocity
NU = 0.01                           # Re_b = Ub h / nu = 100
DT = 0.01                           # fixed; Co ~ 0.55 on the full mesh
P_TOL = 1e-6                        # GAMG, normalised residual, relTol 0
U_TOL = 1e-8                        # velocity solvers, relTol 0
SOLVERS = ("ibmDemFoam", "pimpleFoam")   # --viscous both adds "ibmDemFoam explicit"
BASELINE = "pimpleFoam"
DECOMPOSITION = "x"                 # --decomposition: simple (n 1 1) or (1 n 1)
MAX_DI = 0.6                        # explicit viscous stability bound (ibmDemFoam.C)


def binary(variant):
    """The solver of a variant ("ibmDemFoam explicit" -> ibmDemFoam)."""
    return variant.split()[0]


def viscous(variant):
    return "explicit" if " explicit" in variant else "crankNicolson"


def convection(variant):
    """The RK3 convection of the cartesian path ("... fourthOrder" -> fourthOrder)."""
    return variant.split()[-1] if variant.endswith(" fourthOrder") else "linear"


def diffusion_number(n):
    """nu dt sum 1/h^2 of the benchmark grid."""
    return NU * DT * sum((n[d] / DOMAIN[d]) ** 2 for d in range(3))

FULL = {"n": (128, 64, 64), "steps": 20, "short_steps": 2, "reps": 3, "ranks": (1, 2)}
QUICK = {"n": (32, 16, 16), "steps": 20, "short_steps": 2, "reps": 3, "ranks": (1, 2)}
SETUP_CHECK = {"n": (128, 64, 64), "steps": 2, "short_steps": 0, "reps": 1, "ranks": (1,)}
ACC_T = 25.0                        # Poiseuille accuracy runs: t = 0 .. ACC_T

# ---------------------------------------------------------------------------
# Case files

GAMG = "solver GAMG; smoother GaussSeidel; tolerance %r; relTol 0; maxIter 1000;" % P_TOL

FFT = "solver FFT; tolerance %r; relTol 0;" % P_TOL
IBM_P_SOLVERS = {"GAMG": GAMG, "FFT": FFT}
IBM_P_SOLVER = "GAMG"               # --p-solver FFT: generic path with the FFT solver
IBM_OPERATORS = "generic"           # --operators cartesian: the fluid-step benchmark


def ibm_fv_solution(scheme="crankNicolson", conv="linear"):
    return """solvers
{
    p { %s }
    U { solver PCG; preconditioner DIC; tolerance %r; relTol 0; }
}
RK3 { viscousScheme %s; operators %s;%s pRefCell 0; pRefValue 0; }
""" % (IBM_P_SOLVERS[IBM_P_SOLVER], U_TOL, scheme, IBM_OPERATORS,
       # the cartesian path's convection (generic: fvSchemes div(phi,U))
       " convection %s;" % conv if IBM_OPERATORS == "cartesian" else "")

PIMPLE_FV_SOLUTION = """solvers
{
    p { %s }
    pFinal { $p; }
    U { solver PBiCGStab; preconditioner DILU; tolerance %r; relTol 0; }
    UFinal { $U; }
}
PIMPLE
{
    momentumPredictor yes;
    nOuterCorrectors 1;
    nCorrectors 2;
    nNonOrthogonalCorrectors 0;
    pRefCell 0;
    pRefValue 0;
}
""" % (GAMG, U_TOL)

PIMPLE_FV_SCHEMES = """ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) Gauss linear;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes { default orthogonal; }
"""

SETTINGS = {
    "ibmDemFoam": {
        "algorithm": "low-storage 3-stage Runge-Kutta fractional step, "
                     "explicit central convection, Crank-Nicolson viscous terms, "
                     "one pressure projection per stage (3 Poisson solves per step)",
        "p": "GAMG, smoother GaussSeidel, tolerance %g, relTol 0" % P_TOL,
        "U": "PCG, preconditioner DIC, tolerance %g, relTol 0 (3 Helmholtz solves "
             "per step)" % U_TOL,
        "flow rate": "constant/drivingForceProperties: constantFlowRate, Ubar %g" % UB,
        "fvSchemes": "Gauss linear / linear / orthogonal (ddt unused)",
    },
    "pimpleFoam": {
        "algorithm": "PIMPLE, nOuterCorrectors 1, nCorrectors 2, "
                     "nNonOrthogonalCorrectors 0, momentumPredictor yes "
                     "(2 Poisson solves per step)",
        "turbulence": "constant/turbulenceProperties: simulationType laminar",
        "p": "GAMG, smoother GaussSeidel, tolerance %g, relTol 0 (p and pFinal)" % P_TOL,
        "U": "PBiCGStab, preconditioner DILU, tolerance %g, relTol 0 (U and UFinal)"
             % U_TOL,
        "flow rate": "constant/fvOptions: meanVelocityForce, selectionMode all, "
                     "Ubar (%g 0 0)" % UB,
        "fvSchemes": "ddt backward, div(phi,U) Gauss linear, laplacian Gauss linear "
                     "orthogonal, interpolation linear",
    },
}


def initial_velocity(n):
    """Laminar profile plus a smooth divergence-free perturbation (~10% of Ub).

    u = 3/2 Ub (1 - eta^2) + u', eta = y/h - 1; the perturbation comes from a
    stream function A g(y) cos(kx x) cos(kz z) in the x-y plane and
    B g(y) sin(kx x) cos(2 kz z) in the y-z plane, g = (1 - eta^2)^2, so that
    it vanishes with its normal derivative at both walls and its mean is zero.
    """
    Lx, Ly, Lz = DOMAIN
    kx, kz = 2 * math.pi / Lx, 2 * math.pi / Lz
    A, B = 0.065, 0.03
    hx, hy, hz = (DOMAIN[d] / n[d] for d in range(3))
    cx = [(i + 0.5) * hx for i in range(n[0])]
    cosx = [math.cos(kx * x) for x in cx]
    sinx = [math.sin(kx * x) for x in cx]
    out = []
    for k in range(n[2]):
        z = (k + 0.5) * hz
        cz, sz = math.cos(kz * z), math.sin(kz * z)
        c2z, s2z = math.cos(2 * kz * z), math.sin(2 * kz * z)
        for j in range(n[1]):
            eta = (j + 0.5) * hy / H - 1.0
            g = (1 - eta * eta) ** 2
            dg = -4 * eta * (1 - eta * eta) / H
            ulam = 1.5 * UB * (1 - eta * eta)
            for i in range(n[0]):
                u = ulam + A * dg * cosx[i] * cz
                v = A * kx * g * sinx[i] * cz + B * 2 * kz * g * sinx[i] * s2z
                w = B * dg * sinx[i] * c2z
                out.append("(%.10g %.10g %.10g)" % (u, v, w))
    return "nonuniform List<vector>\n%d\n(\n%s\n)" % (len(out), "\n".join(out))


def control_dict(variant, steps):
    solver = binary(variant)
    return """application %s;
startFrom startTime; startTime 0; stopAt endTime; endTime %r;
deltaT %r; adjustTimeStep no; maxCo 1;
writeControl timeStep; writeInterval 100000000; purgeWrite 0;
writeFormat binary; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 12; runTimeModifiable false;
progressInterval 100000000;
%s
""" % (solver, round(steps * DT, 12), DT,
       'libs ("libfftPoisson.so");' if solver == "ibmDemFoam" else "")


def decompose_dict(ranks):
    n = (ranks, 1, 1) if DECOMPOSITION == "x" else (1, ranks, 1)
    return """numberOfSubdomains %d;
method simple;
simpleCoeffs { n (%d %d %d); delta 0.001; }
""" % ((ranks,) + n)


def prepare_solver(case, variant):
    """The solver's own system and constant files."""
    if binary(variant) == "ibmDemFoam":
        fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
        fc.write(case, "system/fvSolution", ibm_fv_solution(viscous(variant), convection(variant)))
        fc.write(case, "constant/transportProperties",
                 "nu [0 2 -1 0 0 0 0] %r;\n" % NU)
        fc.write(case, "constant/drivingForceProperties",
                 "type constantFlowRate;\nconstantFlowRateCoeffs "
                 "{ direction (1 0 0); Ubar %r; }\n" % UB)
    else:
        fc.write(case, "system/fvSchemes", PIMPLE_FV_SCHEMES)
        fc.write(case, "system/fvSolution", PIMPLE_FV_SOLUTION)
        fc.write(case, "constant/transportProperties",
                 "transportModel Newtonian;\nnu [0 2 -1 0 0 0 0] %r;\n" % NU)
        fc.write(case, "constant/turbulenceProperties",
                 "simulationType laminar;\n")
        fc.write(case, "constant/fvOptions",
                 "momentumSource\n{\n    type meanVelocityForce;\n"
                 "    selectionMode all;\n    fields (U);\n"
                 "    Ubar (%r 0 0);\n}\n" % UB)


def prepare(tag, n, ranks_list):
    """One case per solver and rank count, all from one mesh and one 0/U."""
    root = os.path.join(BENCH_WORK, tag)
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    patches = fc.channel_patches()
    base = os.path.join(root, "mesh")
    os.makedirs(base)
    fc.write(base, "system/blockMeshDict", fc.block_mesh_dict(n, DOMAIN, patches))
    fc.write(base, "system/controlDict", control_dict("blockMesh", 1))
    t0 = time.monotonic()
    fc.run(base, ["blockMesh"], "blockMesh")
    fc.write_fields(base, patches, U=initial_velocity(n))
    print("  mesh %dx%dx%d and initial field: %.1f s"
          % (tuple(n) + (time.monotonic() - t0,)), flush=True)
    cases = {}
    for solver in SOLVERS:
        for ranks in ranks_list:
            case = os.path.join(root, "%s-np%d" % (solver.replace(" ", "-"), ranks))
            shutil.copytree(os.path.join(base, "constant"), os.path.join(case, "constant"))
            shutil.copytree(os.path.join(base, "0"), os.path.join(case, "0"))
            fc.write(case, "system/controlDict", control_dict(solver, 1))
            fc.write(case, "system/decomposeParDict", decompose_dict(ranks))
            prepare_solver(case, solver)
            if ranks > 1:
                fc.run(case, ["decomposePar", "-force"], "decomposePar")
            cases[(solver, ranks)] = case
    return root, cases


def poiseuille_accuracy(root, n):
    """Each solver's steady Poiseuille error at the benchmark's wall-normal
    resolution, viscosity, bulk velocity and time step: a 4 x ny x 4 column
    of the same spacing, from the analytic laminar profile to t = ACC_T, L2
    error of u against 3/2 Ub (1 - (y/h - 1)^2) at the cell centres.  The
    start differs from the discrete steady state by an even, flux-free
    deviation of size O(h^2) whose slowest mode decays as
    exp(-20.2 nu t / h^2): by t = 25 to 0.6% of its initial size."""
    hx, hz = DOMAIN[0] / n[0], DOMAIN[2] / n[2]
    nc = (4, n[1], 4)
    Lc = (4 * hx, DOMAIN[1], 4 * hz)
    patches = fc.channel_patches()
    cen = fc.cell_centres(nc, Lc)
    exact = [1.5 * UB * (1 - (c[1] / H - 1) ** 2) for c in cen]
    U0 = fc.vector_list([(u, 0, 0) for u in exact])
    out = {}
    for solver in SOLVERS:
        case = os.path.join(root, "poiseuille-" + solver.replace(" ", "-"))
        fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(nc, Lc, patches))
        prepare_solver(case, solver)
        steps = int(round(ACC_T / DT))
        fc.write(case, "system/controlDict", control_dict(solver, steps))
        fc.run(case, ["blockMesh"], "blockMesh")
        fc.write_fields(case, patches, U=U0)
        control = control_dict(solver, steps).replace(
            "writeInterval 100000000", "writeInterval %d" % steps).replace(
            "writeFormat binary", "writeFormat ascii")
        wall, _ = timed_run(case, solver, 1, steps, solver + ".accuracy", control)
        u = [v[0] for v in fc.read_internal(case, fc.latest_time(case), "U")]
        err = fc.l2_relative(u, exact)
        out[solver] = {"L2 error of u": fig(err, "1 (relative)"),
                       "steps": steps, "wall": fig(wall, "s")}
        print("  Poiseuille accuracy %-10s 4x%dx4, %d steps of %g: L2 error %.4e"
              % (solver, n[1], steps, DT, err), flush=True)
    e = [out[s]["L2 error of u"]["value"] for s in ("ibmDemFoam", BASELINE)]
    out["relative difference of the errors"] = fig(abs(e[0] - e[1]) / e[1], "1")
    return out


# ---------------------------------------------------------------------------
# Runs and logs

SOLVE_RE = re.compile(r"^(\w+):\s+Solving for (\w+), Initial residual = (\S+), "
                      r"Final residual = (\S+), No Iterations (\d+)", re.M)
SECTION_RE = re.compile(r"^    ([A-Za-z][A-Za-z -]+): (\S+) s \(\d+%\)$", re.M)


def section_times(log):
    """ibmDemFoam's own wall time per step of each part of the stages."""
    with open(log) as f:
        text = f.read()
    part = text[text.rfind("Timing of the time steps"):]
    return {name: fig(float(v), "s per step") for name, v in SECTION_RE.findall(part)}


def timed_run(case, solver, ranks, steps, label, control=None, retries=3):
    """Run solver for steps from time 0; return (wall seconds, log path).
    A run that finds a library half-written (another process rebuilding it
    on this shared machine) is retried after a minute."""
    for attempt in range(retries + 1):
        try:
            return timed_run_once(case, solver, ranks, steps, label, control)
        except fc.RunError as e:
            if attempt == retries or not re.search(
                    r"error while loading shared libraries|undefined symbol", str(e)):
                raise
            print("  (library being rebuilt: retrying in 60 s)", flush=True)
            time.sleep(60)


def timed_run_once(case, solver, ranks, steps, label, control=None):
    fc.write(case, "system/controlDict", control or control_dict(solver, steps))
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    exe = binary(solver)
    cmd = [exe] if ranks == 1 else ["mpirun", "-np", str(ranks), exe, "-parallel"]
    log = os.path.join(case, "log.%s" % label)
    env = dict(os.environ, PWD=os.path.abspath(case))
    with open(log, "w") as f:
        start = time.monotonic()
        rc = subprocess.call(cmd, cwd=case, env=env, stdout=f, stderr=subprocess.STDOUT)
        wall = time.monotonic() - start
    with open(log) as f:
        text = f.read()
    done = len(re.findall(r"^Time = ", text, re.M))
    if rc != 0 or done != steps or not re.search(r"^End\s*$", text, re.M):
        raise fc.RunError("%s (%d ranks, %d steps) failed: exit %d, %d steps done, "
                          "log %s:\n%s" % (solver, ranks, steps, rc, done, log, text[-3000:]))
    return wall, log


def log_summary(case, solver, log, steps):
    """Solver iterations per step and the final driving pressure gradient."""
    with open(log) as f:
        text = f.read()
    solves = {}
    for m in SOLVE_RE.finditer(text):
        field = "p" if m.group(2) in ("p", "psi") else m.group(2)
        solves.setdefault(field, []).append(int(m.group(5)))
    out = {}
    for field in sorted(solves):
        its = solves[field]
        out["%s solves per step" % field] = {"value": len(its) / steps, "unit": "1"}
        out["%s mean iterations per solve" % field] = {
            "value": round(sum(its) / len(its), 3), "unit": "1"}
    if binary(solver) == "pimpleFoam":
        g = re.findall(r"uncorrected Ubar = (\S+), pressure gradient = (\S+)", text)
        gradP, ubulk = float(g[-1][1]), float(g[-1][0].rstrip(","))
    else:
        with open(os.path.join(case, "postProcessing", "drivingForce", "0",
                               "drivingForce.dat")) as f:
            last = f.readlines()[-1].split()
        gradP, ubulk = float(last[1]), float(last[4])
    co = re.search(r"Courant [Nn]umber (?:mean: \S+ )?max: (\S+)", text)
    if co:
        out["max Courant number, first step"] = {"value": float(co.group(1)), "unit": "1"}
    out["final driving pressure gradient x"] = {"value": gradP, "unit": "m/s^2"}
    out["final bulk velocity x"] = {"value": ubulk, "unit": "m/s"}
    return out








def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true",
                      help="32x16x16 mesh, few steps (< 1 min); JSON to tests/work/benchmarks/")
    mode.add_argument("--setup-check", action="store_true",
                      help="full mesh, 1 rank, 2 steps per solver, 1 repetition")
    ap.add_argument("--steps", type=int, help="steps of the long runs")
    ap.add_argument("--short-steps", type=int, help="steps of the short runs subtracted")
    ap.add_argument("--reps", type=int, help="repetitions per configuration")
    ap.add_argument("--ranks", type=int, nargs="+", help="rank counts, e.g. 1 2")
    ap.add_argument("--output", help="JSON path (default: see module doc)")
    ap.add_argument("--p-solver", choices=sorted(IBM_P_SOLVERS), default="GAMG",
                    help="ibmDemFoam's Poisson solver (generic operators)")
    ap.add_argument("--operators", choices=("generic", "cartesian"), default="generic",
                    help="ibmDemFoam's stage operators; cartesian writes fluid-step.json")
    ap.add_argument("--viscous", choices=("crankNicolson", "both"), default="both",
                    help="ibmDemFoam's viscous scheme: both adds the explicit scheme "
                         "as 'ibmDemFoam explicit' (the case's diffusion number allows it)")
    ap.add_argument("--decomposition", choices=("x", "y"), default="x",
                    help="simple (n 1 1) or (1 n 1) for n ranks")
    ap.add_argument("--convection", action="store_true",
                    help="with --operators cartesian: the explicit-viscous variant with RK3 "
                         "convection fourthOrder as well (-> fluid-step-convection.json)")
    args = ap.parse_args()
    if args.convection and (args.operators != "cartesian" or args.viscous != "both"):
        ap.error("--convection needs --operators cartesian (and --viscous both)")
    global IBM_P_SOLVER, IBM_OPERATORS, SOLVERS, DECOMPOSITION
    IBM_P_SOLVER = args.p_solver
    IBM_OPERATORS = args.operators
    DECOMPOSITION = args.decomposition
    if args.viscous == "both":
        SOLVERS = ("ibmDemFoam", "ibmDemFoam explicit", "pimpleFoam")
        SETTINGS["ibmDemFoam explicit"] = {}
    if IBM_OPERATORS == "cartesian":
        IBM_P_SOLVER = "FFT"
        SETTINGS["ibmDemFoam"]["operators"] = (
            "cartesian: (i,j,k) stencils, direct FFT Helmholtz (3 per stage) and Poisson "
            "(1 per stage) solves; the fvSolution solvers are not used")
        SETTINGS["ibmDemFoam"]["U"] = "direct FFT Helmholtz solve per component"
    SETTINGS["ibmDemFoam"]["p"] = (
        "FFT (direct), tolerance %g reported against" % P_TOL if IBM_P_SOLVER == "FFT"
        else SETTINGS["ibmDemFoam"]["p"])
    if "ibmDemFoam explicit" in SETTINGS:
        ex = SETTINGS["ibmDemFoam explicit"] = dict(SETTINGS["ibmDemFoam"])
        ex["algorithm"] = ex["algorithm"].replace("Crank-Nicolson viscous terms",
                                                  "explicit viscous terms (RK3 weights)")
        ex["U"] = "none: u* is explicit (1 Poisson solve per stage, 3 per step)"
    if args.convection:
        SOLVERS = SOLVERS[:2] + ("ibmDemFoam explicit fourthOrder",) + SOLVERS[2:]
        c4 = SETTINGS["ibmDemFoam explicit fourthOrder"] = dict(SETTINGS["ibmDemFoam explicit"])
        c4["algorithm"] = c4["algorithm"].replace("central convection",
                                                  "fourth-order central convection")

    cfg = dict(QUICK if args.quick else SETUP_CHECK if args.setup_check else FULL)
    for key in ("steps", "short_steps", "reps", "ranks"):
        if getattr(args, key) is not None:
            cfg[key] = tuple(args.ranks) if key == "ranks" else getattr(args, key)
    if not 0 <= cfg["short_steps"] < cfg["steps"]:
        ap.error("need 0 <= --short-steps < --steps")
    full = cfg == FULL and DECOMPOSITION == "x" and args.viscous == "both"
    name = ("fluid-step-convection" if args.convection else
            "fluid-step" if IBM_OPERATORS == "cartesian" else "fluid-baseline")
    tag = (name if full else name + "-quick" if cfg == QUICK
           else name + "-setup-check" if cfg == SETUP_CHECK
           else name + "-custom")
    output = args.output or (os.path.join(RESULTS, tag + ".json") if full
                             else os.path.join(BENCH_WORK, tag + ".json"))
    for tool in tuple(map(binary, SOLVERS)) + ("blockMesh", "decomposePar", "mpirun"):
        if shutil.which(tool) is None:
            sys.exit("%s not on PATH: run '. etc/bashrc' first" % tool)

    n, steps, short, reps, ranks_list = (cfg["n"], cfg["steps"], cfg["short_steps"],
                                         cfg["reps"], cfg["ranks"])
    cells = n[0] * n[1] * n[2]
    print("fluid baseline: %dx%dx%d = %d cells, %d - %d steps of %g, %d repetitions, "
          "ranks %s, %d cores" % (n + (cells, steps, short, DT, reps,
                                        " ".join(map(str, ranks_list)), os.cpu_count())),
          flush=True)
    t_start = time.monotonic()
    load_before = os.getloadavg()
    root, cases = prepare(tag, n, ranks_list)
    accuracy = poiseuille_accuracy(root, n)

    runs, per_step, summaries, sections = [], {}, {}, {}
    for rep in range(1, reps + 1):
        for ranks in ranks_list:
            for solver in SOLVERS:
                case = cases[(solver, ranks)]
                w_short, _ = timed_run(case, solver, ranks, short, "%s.short.%d" % (solver, rep))
                w_long, log = timed_run(case, solver, ranks, steps, "%s.long.%d" % (solver, rep))
                est = (w_long - w_short) / (steps - short)
                per_step.setdefault((solver, ranks), []).append(est)
                runs.append({"solver": solver, "ranks": ranks, "repetition": rep,
                             "short run": {"steps": short, "wall": fig(w_short, "s")},
                             "long run": {"steps": steps, "wall": fig(w_long, "s")},
                             "time per step": fig(est, "s")})
                summaries[(solver, ranks)] = log_summary(case, solver, log, steps)
                if binary(solver) == "ibmDemFoam":
                    sections.setdefault((solver, ranks), []).append(section_times(log))
                print("  rep %d  %-10s %d rank%s  %6.2f s (%d steps) - %6.2f s (%d steps)"
                      "  -> %.4f s/step" % (rep, solver, ranks, "s" if ranks > 1 else " ",
                                            w_long, steps, w_short, short, est), flush=True)

    results = {}
    for (solver, ranks), ests in sorted(per_step.items()):
        med = statistics.median(ests)
        results.setdefault(solver, {})["%d ranks" % ranks] = {
            "ranks": ranks,
            "time per step": fig(med, "s"),
            "time per step, spread over repetitions": fig(max(ests) - min(ests), "s"),
            "time per cell-step": fig(med / cells, "s"),
            "time per cell-step (ns)": fig(med / cells * 1e9, "ns"),
            "rank-time per cell-step (ns)": fig(med * ranks / cells * 1e9, "ns"),
            "per repetition time per step": fig(ests, "s"),
            "log summary (last long run)": summaries[(solver, ranks)],
        }
        if (solver, ranks) in sections:
            reps_ = sections[(solver, ranks)]
            results[solver]["%d ranks" % ranks][
                "stage sections (solver's own timing, median over the long runs)"] = {
                k: fig(statistics.median(r[k]["value"] for r in reps_), "s per step")
                for k in reps_[0]}
    ratios = {}
    for ranks in ranks_list:
        tb = results[BASELINE]["%d ranks" % ranks]["time per step"]["value"]
        for solver in SOLVERS:
            if solver == BASELINE:
                continue
            ti = results[solver]["%d ranks" % ranks]["time per step"]["value"]
            key = "%d ranks" % ranks if solver == "ibmDemFoam" else "%d ranks, %s" % (
                ranks, solver)
            ratios[key] = fig(tb / ti, "1 (pimpleFoam time / %s time; > 1: ibmDemFoam "
                                       "faster)" % solver)
    speedup = {}
    if len(ranks_list) > 1:
        r0, r1 = ranks_list[0], ranks_list[-1]
        for solver in SOLVERS:
            t0 = results[solver]["%d ranks" % r0]["time per step"]["value"]
            t1 = results[solver]["%d ranks" % r1]["time per step"]["value"]
            speedup[solver] = {"ranks": "%d -> %d" % (r0, r1), "speed-up": fig(t0 / t1, "1"),
                               "parallel efficiency": fig(t0 / t1 * r0 / r1, "1")}

    hx, hy, hz = (DOMAIN[d] / n[d] for d in range(3))
    report = {
        "benchmark": "%s: ibmDemFoam (operators %s, Poisson solver %s) vs Debian's OpenFOAM "
                     "v1912 pimpleFoam" % (name, IBM_OPERATORS, IBM_P_SOLVER),
        "configuration": "full" if full else tag,
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(load_before),
        "project commit": git_commit(),
        "solver binaries": {s: fc.project_path(shutil.which(binary(s))) for s in SOLVERS},
        "OpenFOAM": "Debian's OpenFOAM v1912 packages (pimpleFoam, blockMesh, "
                    "decomposePar); ibmDemFoam built against them with wmake",
        "case": {
            "mesh": {"cells": list(n), "total cells": cells,
                     "domain": fig(list(DOMAIN), "m (Lx Ly Lz), 4h x 2h x 2h, h = 1"),
                     "spacing": fig([hx, hy, hz], "m"), "grading": "uniform, one block",
                     "boundaries": "x and z cyclic, y = 0 and 2h noSlip walls; "
                                   "p zeroGradient at walls"},
            "nu": fig(NU, "m^2/s"), "bulk velocity": fig(UB, "m/s"),
            "bulk Reynolds number Ub h / nu": fig(UB * H / NU, "1"),
            "deltaT": fig(DT, "s"), "adjustTimeStep": False,
            "initial field": " ".join(initial_velocity.__doc__.split()),
            "diffusion number nu dt sum(1/h^2)": fig(diffusion_number(n), "1"),
            "explicit viscous stability bound on it": fig(MAX_DI, "1"),
            "steps of long runs": steps, "steps of short runs": short,
            "simulated time of long runs": fig(steps * DT, "s"),
            "decomposition": "decomposePar simple %s for n ranks; 1 rank: serial "
                             "run without mpirun" % ("(n 1 1)" if DECOMPOSITION == "x"
                                                     else "(1 n 1)"),
            "writing": "no fields written during the timed runs",
        },
        "solvers": SETTINGS,
        "timing method": (
            "wall clock (Python time.monotonic) of the whole solver process "
            "(mpirun for >1 rank); time per step = (wall of %d-step run - wall of "
            "%d-step run) / %d, both runs from the same initial state, which removes "
            "start-up and first-step costs identically for both solvers; per "
            "configuration the median over %d repetitions; runs interleaved by "
            "repetition, rank count and solver" % (steps, short, steps - short, reps)),
        "baseline": BASELINE,
        "results": results,
        "ratio pimpleFoam / ibmDemFoam, time per step": ratios,
        "ratio pimpleFoam / ibmDemFoam, time per unit of simulated time": {
            "value": "equal to the ratio per step: both solvers run the same deltaT",
            "deltaT": fig(DT, "s")},
        "Poiseuille accuracy at this resolution and deltaT": accuracy,
        "parallel speed-up": speedup,
        "runs": runs,
        "work folder": os.path.relpath(root, fc.PROJECT),
        "benchmark wall time": fig(round(time.monotonic() - t_start, 1), "s"),
    }
    write_json(output, report)

    print("\n%-11s %5s %14s %18s %18s" % ("solver", "ranks", "s/step", "ns/cell-step",
                                           "ns/(cell-step/rank)"))
    for solver in SOLVERS:
        for ranks in ranks_list:
            r = results[solver]["%d ranks" % ranks]
            print("%-11s %5d %14.5f %18.1f %18.1f" % (
                solver, ranks, r["time per step"]["value"],
                r["time per cell-step (ns)"]["value"],
                r["rank-time per cell-step (ns)"]["value"]))
    for key, r in ratios.items():
        print("pimpleFoam/ibmDemFoam at %s: %.3f" % (key, r["value"]))
    for solver, s in speedup.items():
        print("speed-up %s %s: %.3f" % (solver, s["ranks"], s["speed-up"]["value"]))
    print("written %s (%.0f s)" % (os.path.relpath(output, fc.PROJECT),
                                   time.monotonic() - t_start))


if __name__ == "__main__":
    main()
