# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the DEM tests: demFoam cases, particle states, cloud fields.

Units are SI throughout; most tests use D = 1 m spheres so that the
analytic references read simply.
"""
import math
import os
import re

from ibmDem.cloud import read_field, state  # noqa: F401 (dc.state, ...)
from testlib import foamcase as fc

PI = math.pi
FV_SOLUTION = "solvers {}\n"


def patches(periodic=("x", "z")):
    """Cyclic pairs in the periodic directions, walls elsewhere."""
    out = {}
    for d in "xyz":
        for side in ("min", "max"):
            typ = "cyclic" if d in periodic else "wall"
            out[d + side] = (d + side, typ)
    return out


def case(name, n, L, cloud, endTime, deltaT, writeInterval=None, periodic=("x", "z"),
         origin=(0, 0, 0), decompose=None, extra_files=None, cloud_name="particles"):
    """A meshed demFoam case; cloud is the body of constant/<cloud>Properties."""
    c = fc.new_case("dem-" + name)   # prefix: tests/work is shared with other groups
    fc.write(c, "system/blockMeshDict",
             fc.block_mesh_dict(n, L, patches(periodic), origin=origin))
    fc.write(c, "system/controlDict",
             fc.control_dict(endTime, deltaT, writeInterval, application="demFoam"))
    fc.write(c, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(c, "system/fvSolution", FV_SOLUTION)
    fc.write(c, "constant/%sProperties" % cloud_name, cloud)
    for rel, text in (extra_files or {}).items():
        path = os.path.join(c, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
    if decompose:
        nproc = decompose[0] * decompose[1] * decompose[2]
        fc.write(c, "system/decomposeParDict",
                 "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d %d %d); }\n"
                 % ((nproc,) + tuple(decompose)))
    fc.run(c, ["blockMesh"], "blockMesh")
    return c


def properties(contact, initial="", rhoP=1.0, rhoF=0.0, g=(0, 0, 0), buoyancy="no",
               nSubSteps="auto", extra=""):
    """Body of constant/particlesProperties; contact: linearSpringDashpotCoeffs body."""
    return """rhoP %r;
rhoF %r;
g (%r %r %r);
buoyancy %s;
nSubSteps %s;
%s
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs
{
%s
}
%s
""" % (rhoP, rhoF, g[0], g[1], g[2], buoyancy, nSubSteps, extra, contact, initial)


def field_text(cls, values):
    """An IOField file body."""
    if cls == "vectorField":
        body = "\n".join("(%.17g %.17g %.17g)" % tuple(v) for v in values)
    elif cls == "labelField":
        body = "\n".join("%d" % v for v in values)
    else:
        body = "\n".join("%.17g" % v for v in values)
    return "%d\n(\n%s\n)\n" % (len(values), body)


def write_state(case_dir, particles, time="0", cloud="particles"):
    """A particle state at time: particles is a list of dicts with x, d and
    optionally U, omega, fixed."""
    n = len(particles)
    fields = {
        "centre": ("vectorField", [p["x"] for p in particles]),
        "d": ("scalarField", [p["d"] for p in particles]),
        "U": ("vectorField", [p.get("U", (0, 0, 0)) for p in particles]),
        "omega": ("vectorField", [p.get("omega", (0, 0, 0)) for p in particles]),
        "fixed": ("labelField", [int(p.get("fixed", 0)) for p in particles]),
        "id": ("labelField", list(range(n))),
    }
    for name, (cls, values) in fields.items():
        fc.write(case_dir, "%s/lagrangian/%s/%s" % (time, cloud, name),
                 field_text(cls, values), cls=cls)


def damping_ratio(eps):
    le = math.log(eps)
    return -le / math.sqrt(PI ** 2 + le ** 2)


def contact_duration(kn, m_eff, eps):
    """Analytic duration of a linear spring-dashpot contact (exact)."""
    cn = 2 * damping_ratio(eps) * math.sqrt(m_eff * kn)
    return PI / math.sqrt(kn / m_eff - (cn / (2 * m_eff)) ** 2)


def sphere_mass(d, rho):
    return rho * PI / 6 * d ** 3


def log_values(case_dir, log, pattern):
    return fc.log_values(case_dir, log, pattern)


def cpu_flags():
    """The CPU's feature flags (/proc/cpuinfo; empty where there is none)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def widest_kernel(flags=None):
    """The contact kernel (and kicks) 'vectorise yes' runs on this CPU, as
    demLanes::widest() chooses: avx512 (F, DQ, VL), avx2 or no."""
    flags = cpu_flags() if flags is None else flags
    if {"avx512f", "avx512dq", "avx512vl"} <= flags:
        return "avx512"
    return "avx2" if "avx2" in flags else "no"


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))
