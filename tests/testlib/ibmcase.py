# SPDX-License-Identifier: GPL-3.0-or-later
"""Cases of the immersed-boundary tests and validation runs: spheres given by
a particle file in a box of cubic cells, with ibmDemFoam."""
import math
import os
import re
import time

from testlib import foamcase as fc  # noqa: E402


def periodic_patches():
    return {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
            "ymin": ("ymin", "cyclic"), "ymax": ("ymax", "cyclic"),
            "zmin": ("zmin", "cyclic"), "zmax": ("zmax", "cyclic")}


def particles_dict(motion="holdAll yes;", rhoF=1.0, forceRange=None):
    fr = "forceRange %r; " % forceRange if forceRange else ""
    return """rhoP 2; rhoF %r; g (0 -1 0); buoyancy yes; nSubSteps 1;
%s
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { %sknByWeight 17000; epsD 0.3; muC 0.4; }
initialParticles { type file; fileCoeffs { file "constant/particles.dat"; } }
""" % (rhoF, motion, fr)


def ibm_dict(kernel="roma3", nPasses=2, retraction=0.0, active="yes"):
    return ("active %s; cloud particles; kernel %s; nPasses %d; retraction %r;\n"
            % (active, kernel, nPasses, retraction))


def sphere_case(name, n, L, spheres, nu, Ubar, endTime, deltaT, patches=None,
                viscous="explicit", operators="cartesian", ibm=None, motion="holdAll yes;",
                writeInterval=None, decomposition=None, control="maxDi 0.5;",
                adjust="no", U0="uniform (0 0 0)"):
    """spheres: list of (x, y, z, d); driven at bulk velocity Ubar in x."""
    patches = patches or periodic_patches()
    case = fc.new_case(name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(
        endTime, deltaT, writeInterval,
        "adjustTimeStep %s; maxCo 0.5; progressInterval 100; %s" % (adjust, control)))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution(
        viscous, 1e-12, "FFT", "FFT", operators))
    fc.constant_dicts(case, nu, ("flowRate", Ubar))
    fc.write(case, "constant/particlesProperties", particles_dict(motion))
    fc.write(case, "constant/immersedBoundaryProperties", ibm if ibm is not None else ibm_dict())
    with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
        for s in spheres:
            f.write("%.17g %.17g %.17g %.17g\n" % tuple(s))
    fc.write_fields(case, patches, U=U0)
    if decomposition:
        method, parts = decomposition
        fc.write(case, "system/decomposeParDict",
                 "numberOfSubdomains %d;\nmethod %s;\ncoeffs { n (%d %d %d); }\n"
                 % ((parts[0] * parts[1] * parts[2], method) + tuple(parts)))
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def read_cloud_field(case, time_name, field, cloud="particles"):
    """A lagrangian field of the cloud at a time, as a list (vectors as tuples)."""
    path = os.path.join(case, time_name, "lagrangian", cloud, field)
    with open(path) as f:
        text = f.read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    u = re.search(r"(\d+)\s*\{([^}]*)\}", text)
    m = re.search(r"(\d+)\s*\(", text)
    if u and (not m or u.start() < m.start()):
        v = u.group(2).strip()
        value = tuple(float(x) for x in v.strip("()").split()) if v.startswith("(") else float(v)
        return [value] * int(u.group(1))
    body = text[m.end():]
    n = int(m.group(1))
    if body.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    return [float(x) for x in body[:body.index(")")].split()[:n]]


def drag_history(case, log="ibmDemFoam"):
    """Per step: (max residual, rms residual) of the forcing from the log."""
    return fc.log_values(case, log, r"residual \|U_d - U\| max (\S+)")


def set_convection(case, convection):
    """RK3 convection of the cartesian path (fvSolution RK3 { operators
    cartesian; }): fourthOrder (the default), linear or cubic; written even
    for the default, so that the case names its scheme."""
    path = os.path.join(case, "system", "fvSolution")
    text, n = re.subn(r"operators cartesian;", "operators cartesian; convection %s;" % convection,
                      open(path).read(), count=1)
    assert n == 1, path
    open(path, "w").write(text)


def stokes_case(phi, resolution, retraction, name=None, nPasses=2, convection="fourthOrder"):
    """One sphere of D = 1 in the periodic cube of solid fraction phi, about
    `resolution` cells per diameter; Re = U D/nu = 0.01; explicit viscous
    terms at diffusion number 0.45 for 0.6 viscous times L^2/nu (steady to
    1e-8).  Returns (K, D/dx, cells, steps, wall time [s], balance error)."""
    D, nu, U = 1.0, 1.0, 0.01
    L = D * (math.pi / 6 / phi) ** (1 / 3)
    N = int(round(L / D * resolution))
    h = L / N
    dt = 0.45 * h * h / (3 * nu)
    T = 0.6 * L * L / nu
    case = sphere_case(name or "stokesArray-%g-%d-%g" % (phi, N, retraction),
                          (N, N, N), (L, L, L), [(L / 2, L / 2, L / 2, D)], nu, U, T, dt,
                          ibm=ibm_dict(retraction=retraction, nPasses=nPasses),
                          writeInterval=T)
    set_convection(case, convection)
    start = time.time()
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    wall = time.time() - start
    F = read_cloud_field(case, fc.latest_time(case), "hydroForce")[0][0]
    g = [float(l.split()[1]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    balance = abs(F - g[-1] * L ** 3) / F
    K = F / (6 * math.pi * nu * 0.5 * D * U)
    return K, D / h, N ** 3, len(g), wall, balance


def slab_volume(y, r, a, b):
    """Volume of the sphere (centre height y, radius r) between heights a and b."""
    def below(h):
        t = max(-r, min(r, h - y))
        return math.pi * (r * r * (t + r) - (t ** 3 + r ** 3) / 3)
    return below(b) - below(a)


def bed_profile(centres, d, L, h):
    """Plane-averaged solid fraction per cell layer (exact sphere-slab volumes),
    and the bed height where it falls below 0.1 (from the top down, linear)."""
    ny = int(round(L[1] / h))
    frac = [0.0] * ny
    for (x, y, z), di in zip(centres, d):
        r = di / 2
        for j in range(max(0, int((y - r) / h)), min(ny, int((y + r) / h) + 1)):
            frac[j] += slab_volume(y, r, j * h, (j + 1) * h)
    frac = [f / (L[0] * L[2] * h) for f in frac]
    hb = 0.0
    for j in range(ny - 1, 0, -1):
        if frac[j - 1] >= 0.1 > frac[j]:
            yj, yjm = (j + 0.5) * h, (j - 0.5) * h
            hb = yjm + (frac[j - 1] - 0.1) / (frac[j - 1] - frac[j]) * (yj - yjm)
            break
    return frac, hb


def settle_bed(case, nParticles, L, D, bedTop, seed=1):
    """Settle nParticles spheres of diameter D (the paper's contact parameters,
    Delta_c = D/10) with demFoam in the meshed case: the bed at rest becomes
    the state of time 0.  Returns demFoam's wall time [s]."""
    fc.write(case, "constant/particlesProperties", """rhoP 2.5; rhoF 1; g (0 -0.666666666667 0);
buoyancy yes; nSubSteps auto; substepsPerContact 10;
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { forceRange %r; knByWeight 17000; epsD 0.3; muC 0.4; }
initialParticles
{
    type random;
    randomCoeffs { nParticles %d; diameters (%r); boxMin (0 0 0); boxMax (%r %r %r); seed %d; }
}
settle { kineticEnergyRatio 1e-4; }
""" % (D / 10, nParticles, D, L[0], bedTop, L[2], seed))
    fc.write(case, "system/controlDict", fc.control_dict(
        400, 0.1, 400, "", application="demFoam", writeControl="runTime"))
    start = time.time()
    fc.run(case, ["demFoam"], "demFoam")
    wall = time.time() - start
    for t in os.listdir(case):
        try:
            if float(t) > 0:
                import shutil
                shutil.rmtree(os.path.join(case, t))
        except ValueError:
            pass
    return wall


def fixed_bed_case(name, n, D, nParticles, Re_b=700.0, endTime=None, steps=1000,
                   resolution=10, decomposition=None):
    """The hard case of issue 11: a bed settled by demFoam at D/dx = resolution,
    held fixed under the laminar closed-channel flow of LC1 (Re_b = 2H u_b/nu =
    700 over the fluid height 2H above the bed, u_b = 1): explicit viscous
    terms, maxCo 0.5, the laminar profile above the bed as the start."""
    h = D / resolution
    L = tuple(x * h for x in n)
    patches = fc.channel_patches()
    case = fc.new_case(name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution("explicit", 1e-12, "FFT", "FFT",
                                                       "cartesian"))
    fc.write(case, "system/controlDict", fc.control_dict(1, 1))
    fc.run(case, ["blockMesh"], "blockMesh")
    # Placed at random at solid fraction 0.2 (random placement stalls near 0.3)
    top = min(L[1] - D, nParticles * math.pi / 6 * D ** 3 / (0.2 * L[0] * L[2]))
    settle_wall = settle_bed(case, nParticles, L, D, top)
    centres = read_cloud_field(case, "0", "centre")
    d = read_cloud_field(case, "0", "d")
    frac, hb = bed_profile(centres, d, L, h)
    H2 = L[1] - hb
    nu = H2 * 1.0 / Re_b
    Ubar = H2 / L[1]
    fc.constant_dicts(case, nu, ("flowRate", Ubar))
    props = open(os.path.join(case, "constant", "particlesProperties")).read()
    props = props.replace("buoyancy yes;", "buoyancy yes; holdAll yes;")
    with open(os.path.join(case, "constant", "particlesProperties"), "w") as f:
        f.write(props)
    fc.write(case, "constant/immersedBoundaryProperties", ibm_dict(retraction=0.3))
    U = []
    for (x, y, z) in fc.cell_centres(n, L):
        eta = (y - hb) / H2
        U.append((6 * eta * (1 - eta) if eta > 0 else 0.0, 0.0, 0.0))
    fc.write_fields(case, patches, U=fc.vector_list(U))
    dt = 0.5 * h / 1.5
    fc.write(case, "system/controlDict", fc.control_dict(
        endTime or steps * dt, dt, endTime or steps * dt,
        "adjustTimeStep no; maxCo 0.8; maxDi 0.5; progressInterval 50;"))
    if decomposition:
        parts = decomposition
        fc.write(case, "system/decomposeParDict",
                 "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d %d %d); }\n"
                 % ((parts[0] * parts[1] * parts[2],) + tuple(parts)))
    info = {"bed height / D": hb / D, "fluid height 2H / D": H2 / D, "nu": nu,
            "Ubar (whole box)": Ubar, "particles": len(centres), "D/dx": resolution,
            "cells": n[0] * n[1] * n[2], "settle wall time [s]": settle_wall,
            "bed solid fraction (1 D above the wall to 1 D below the top)":
                sum(frac[int(1 / h):int((hb - 1) / h)]) / max(1, len(frac[int(1 / h):int((hb - 1) / h)])),
            "deltaT": dt}
    return case, info, L


def inner_velocity(case, time_name, n, L, u_b=1.0):
    """Mean and largest |u|/u_b over the cells whose centres lie inside a sphere."""
    U = fc.read_internal(case, time_name, "U")
    centres = read_cloud_field(case, time_name, "centre")
    d = read_cloud_field(case, time_name, "d")
    h = L[0] / n[0]
    inside = [False] * len(U)
    for (x, y, z), di in zip(centres, d):
        r = di / 2
        for k in range(int((z - r) / h) - 1, int((z + r) / h) + 2):
            for j in range(max(0, int((y - r) / h) - 1), min(n[1], int((y + r) / h) + 2)):
                for i in range(int((x - r) / h) - 1, int((x + r) / h) + 2):
                    cx, cy, cz = (i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h
                    if (cx - x) ** 2 + (cy - y) ** 2 + (cz - z) ** 2 < r * r:
                        inside[(i % n[0]) + n[0] * (j + n[1] * (k % n[2]))] = True
    mags = [math.sqrt(sum(c * c for c in U[c_])) for c_ in range(len(U)) if inside[c_]]
    return sum(mags) / len(mags) / u_b, max(mags) / u_b, len(mags)


def free_particles_dict(rhoP=2.0, rhoF=1.0, g=(0.0, -1.0, 0.0), nSubSteps="auto", extra=""):
    """A cloud of free spheres (the coupled mode moves them): linear
    spring-dashpot contacts at the paper's parameters."""
    return """rhoP %r; rhoF %r; g (%r %r %r); buoyancy yes; nSubSteps %s;
%s
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { knByWeight 17000; epsD 0.3; muC 0.4; }
initialParticles { type file; fileCoeffs { file "constant/particles.dat"; } }
""" % ((rhoP, rhoF) + tuple(g) + (nSubSteps, extra))


def cloud_state(case, time_name):
    """{id: (centre, U, omega, hydroForce)} of the cloud at a time."""
    ids = read_cloud_field(case, time_name, "id")
    fields = [read_cloud_field(case, time_name, f)
              for f in ("centre", "U", "omega", "hydroForce")]
    return {i: tuple(f[k] for f in fields) for k, i in enumerate(ids)}


STEP_PARTS = ("explicit terms", "momentum solve", "flux and divergence", "Poisson solve",
              "corrections", "immersed-boundary forcing", "particle equations", "DEM",
              "time-step control and output")


def step_parts(case, log="ibmDemFoam"):
    """The step time by part [s per step] of the run's timing report, and
    the wall time per cell-step [ns]."""
    text = open(os.path.join(case, "log." + log)).read()
    text = text[text.rindex("Timing of the time steps"):]
    parts = {p: float(m.group(1)) for p in STEP_PARTS
             for m in [re.search(r"    %s: (\S+) s" % re.escape(p), text)] if m}
    return parts, float(re.search(r"per cell-step: (\S+) ns", text).group(1))


def release_bed(case):
    """Free the bed of fixed_bed_case: the coupled mode, no holdAll."""
    path = os.path.join(case, "constant", "particlesProperties")
    props = open(path).read().replace(" holdAll yes;", "")
    with open(path, "w") as f:
        f.write(props)
    fc.write(case, "constant/couplingProperties", "mode coupled;\n")


# Deliberate defects of the bed cases (fixed_bed_case, release_bed), which
# their validations' bounds must catch: {name: (what, [(file, old, new)])};
# a new that is a number scales the value old (a regular expression) matches
BED_DEFECTS = {
    "flowRate": ("the controller's flow rate 1e-9 above the target",
                 [("constant/drivingForceProperties", r"Ubar (\S+);", 1 + 1e-9)]),
    "fastFlow": ("the flow rate 10% above the target",
                 [("constant/drivingForceProperties", r"Ubar (\S+);", 1.1)]),
    "nPasses": ("one forcing pass (nPasses 1)",
                [("constant/immersedBoundaryProperties", "nPasses 2;", "nPasses 1;")]),
    "retraction": ("the markers on the surface (retraction 0)",
                   [("constant/immersedBoundaryProperties", "retraction 0.3;", "retraction 0;")]),
    "virtualMass": ("no virtual mass (virtualMass 0)",
                    [("constant/immersedBoundaryProperties", "retraction 0.3;",
                      "retraction 0.3; virtualMass 0;")]),
    "soft": ("contacts 100 times softer (knByWeight 170)",
             [("constant/particlesProperties", "knByWeight 17000;", "knByWeight 170;")]),
    "light": ("the density ratio 1.05 instead of 2.5 (rhoP 1.05)",
              [("constant/particlesProperties", "rhoP 2.5;", "rhoP 1.05;")]),
}


def bed_defect(case, name):
    """Put the defect BED_DEFECTS[name] into the bed case; its description."""
    what, edits = BED_DEFECTS[name]
    for rel, old, new in edits:
        path = os.path.join(case, rel)
        text = open(path).read()
        if isinstance(new, float):
            m = re.search(old, text)
            text = text[:m.start(1)] + repr(float(m.group(1)) * new) + text[m.end(1):]
        elif old in text:
            text = text.replace(old, new)
        else:
            raise ValueError("%s: no '%s' to change" % (rel, old))
        with open(path, "w") as f:
            f.write(text)
    return what
