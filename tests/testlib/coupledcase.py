# SPDX-License-Identifier: GPL-3.0-or-later
"""Cases of the coupled (free-particle) validation runs and tests: free spheres
in a box of cubic cells under gravity, with ibmDemFoam in `mode coupled`."""
import json
import math
import os
import re
import time

from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402


def particles_dict(rhoP, rhoF, g, motion="", nSubSteps="auto", kn=None):
    """The cloud with the paper's contact parameters (Delta_c one grid
    spacing); kn [N/m] instead of 17000 weights per D for spheres without
    net weight."""
    stiffness = "kn %r;" % kn if kn else "knByWeight 17000;"
    return """rhoP %r; rhoF %r; g (%r %r %r); buoyancy yes; nSubSteps %s;
%s
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { %s epsD 0.3; muC 0.4; }
initialParticles { type file; fileCoeffs { file "constant/particles.dat"; } }
""" % ((rhoP, rhoF) + tuple(g) + (nSubSteps, motion, stiffness))


def velocity_file(patches, value, wall_velocity=None):
    """0/U: noSlip walls (or fixedValue at the velocity wall_velocity[name]),
    slip for 'patch', cyclic."""
    bf = []
    for name, typ in patches.values():
        if typ == "cyclic":
            bf.append("    %s { type cyclic; }" % name)
        elif wall_velocity and name in wall_velocity:
            bf.append("    %s { type fixedValue; value uniform (%r %r %r); }"
                      % ((name,) + tuple(wall_velocity[name])))
        elif typ == "wall":
            bf.append("    %s { type noSlip; }" % name)
        else:
            bf.append("    %s { type slip; }" % name)
    return ("dimensions [0 1 -1 0 0 0 0];\ninternalField %s;\nboundaryField\n{\n%s\n}\n"
            % (value, "\n".join(bf)))


def sphere_box(name, n, L, spheres, nu, rhoP, rhoF, g, steps, deltaT, writeEvery,
               patches=None, driving=("gradP", (0, 0, 0)), mode="coupled",
               operators="cartesian", viscous="explicit", U0="uniform (0 0 0)",
               wall_velocity=None, motion="", retraction=0.3, nSubSteps="auto",
               adjust="no", maxCo=0.5, kn=None):
    """spheres: (x, y, z, d) each; driving: ('gradP', vector) or
    ('flowRate', (direction, Ubar)); steps of deltaT, written every
    writeEvery steps (a divisor of steps, so that the end is written)."""
    patches = patches or ic.periodic_patches()
    case = fc.new_case(name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(
        steps * deltaT, deltaT, writeEvery,
        "adjustTimeStep %s; maxCo %r; maxDi 0.45; progressInterval 100;" % (adjust, maxCo),
        writeControl="timeStep"))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution(viscous, 1e-12, "FFT", "FFT", operators))
    kind, value = driving
    if kind == "flowRate":
        direction, Ubar = value
        fc.write(case, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] %r;\n" % nu)
        fc.write(case, "constant/drivingForceProperties",
                 "type constantFlowRate;\nconstantFlowRateCoeffs { direction (%r %r %r); "
                 "Ubar %r; }\n" % (tuple(direction) + (Ubar,)))
    else:
        fc.constant_dicts(case, nu, driving)
    fc.write(case, "constant/couplingProperties", "mode %s;\n" % mode)
    fc.write(case, "constant/particlesProperties",
             particles_dict(rhoP, rhoF, g, motion, nSubSteps, kn))
    fc.write(case, "constant/immersedBoundaryProperties", ic.ibm_dict(retraction=retraction))
    with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
        for s in spheres:
            f.write("%.17g %.17g %.17g %.17g\n" % tuple(s))
    fc.write(case, "0/U", velocity_file(patches, U0, wall_velocity), "volVectorField")
    _, body = fc.field_file("[0 2 -2 0 0 0 0]", "uniform 0", patches, "scalar")
    fc.write(case, "0/p", body, "volScalarField")
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def run(case, np=1):
    """ibmDemFoam in case (niced); returns its wall time [s]."""
    start = time.time()
    fc.run(case, ["nice", "-n", "10", "ibmDemFoam"] if np == 1 and os.nice(0) < 10
           else ["ibmDemFoam"],
           "ibmDemFoam", np=np)
    return time.time() - start


def written_times(case):
    """[(t, folder name)] of the time folders in case, in order."""
    return sorted((float(d), d) for d in os.listdir(case)
                  if re.fullmatch(r"[0-9]+(\.[0-9]*)?(e[+-]?[0-9]+)?", d))


def history(case, cloud="particles"):
    """[(t, centres, U, omega)] over the written times that hold the cloud."""
    return [(t, ic.read_cloud_field(case, d, "centre", cloud),
             ic.read_cloud_field(case, d, "U", cloud),
             ic.read_cloud_field(case, d, "omega", cloud))
            for t, d in written_times(case)
            if os.path.isdir(os.path.join(case, d, "lagrangian", cloud))]


def blew_up(case):
    """A non-finite number in the solver's log."""
    with open(os.path.join(case, "log.ibmDemFoam")) as f:
        return re.search(r"\b(nan|inf)\b", f.read(), re.I) is not None


def steady_value(series, fraction=0.25):
    """Mean of the last fraction of a series and its relative spread there."""
    tail = series[-max(2, int(len(series) * fraction)):]
    mean = sum(tail) / len(tail)
    return mean, (max(tail) - min(tail)) / abs(mean) if mean else float("inf")


def merged_runs(path, runs, key, defaults=None):
    """The runs of the results file at path (read now: another invocation
    may have written meanwhile) that no new run replaces (same values of
    the keys; defaults: the value of a key that older rows do not have),
    and the new runs."""
    old = json.load(open(path))["runs"] if os.path.exists(path) else []
    defaults = defaults or {}
    same = lambda a, b: all(a.get(k, defaults.get(k)) == b[k] for k in key)  # noqa: E731
    return [r for r in old if not any(same(r, n) for n in runs)] + runs


def cells(n):
    return n[0] * n[1] * n[2]


def grid(box, resolution, D=1.0):
    """Cell counts and lengths of a box of box[i] diameters at D/dx resolution."""
    n = tuple(int(round(b * resolution)) for b in box)
    return n, tuple(c * D / resolution for c in n)


def sphere_volume(d):
    return math.pi / 6 * d ** 3


def prune_fields(case):
    """Remove the volume fields of every written time but the last (the
    cloud stays): a run written every few steps would fill the disk."""
    for _, d in written_times(case)[1:-1]:
        for f in os.listdir(os.path.join(case, d)):
            if os.path.isfile(os.path.join(case, d, f)):
                os.remove(os.path.join(case, d, f))


def finished_wall_time(case):
    """The wall time [s] of a finished ibmDemFoam run in case (its log's last
    ClockTime), None if there is none."""
    try:
        with open(os.path.join(case, "log.ibmDemFoam")) as f:
            text = f.read()
    except OSError:
        return None
    clocks = re.findall(r"ClockTime = (\S+) s", text)
    return float(clocks[-1]) if clocks and re.search(r"^End\s*$", text, re.M) else None


def quarter_drift(series):
    """Relative change of the mean from the third to the last quarter of a
    series: near zero once it is steady (noise averages out)."""
    q = len(series) // 4
    third, last = series[-2 * q:-q], series[-q:]
    return (sum(last) / len(last)) / (sum(third) / len(third)) - 1
