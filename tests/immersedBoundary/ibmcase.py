"""Cases of the immersed-boundary tests and validation runs: spheres given by
a particle file in a box of cubic cells, with ibmDemFoam."""
import math
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import foamcase as fc  # noqa: E402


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
    m = re.search(r"(\d+)\s*\(", text)
    body = text[m.end():]
    n = int(m.group(1))
    if body.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    return [float(x) for x in body[:body.index(")")].split()[:n]]


def drag_history(case, log="ibmDemFoam"):
    """Per step: (max residual, rms residual) of the forcing from the log."""
    return fc.log_values(case, log, r"residual \|U_d - U\| max (\S+)")


def stokes_case(phi, resolution, retraction, name=None, nPasses=2):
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
    case = ic.sphere_case(name or "stokesArray-%g-%d-%g" % (phi, N, retraction),
                          (N, N, N), (L, L, L), [(L / 2, L / 2, L / 2, D)], nu, U, T, dt,
                          ibm=ic.ibm_dict(retraction=retraction, nPasses=nPasses),
                          writeInterval=T)
    start = time.time()
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    wall = time.time() - start
    F = ic.read_cloud_field(case, fc.latest_time(case), "hydroForce")[0][0]
    g = [float(l.split()[1]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    balance = abs(F - g[-1] * L ** 3) / F
    K = F / (6 * math.pi * nu * 0.5 * D * U)
    return K, D / h, N ** 3, len(g), wall, balance
