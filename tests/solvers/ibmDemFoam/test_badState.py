# SPDX-License-Identifier: GPL-3.0-or-later
"""A coupled run never goes on from a broken state nor dies by a signal: a
restart state with a particle below the wall or two particles at one
centre, a fixed time step that runs away, and a sphere whose kernel support
reaches the fringe region each stop ibmDemFoam with a FatalError that names
what is wrong (the particle or the cell, the file or the keyword), and no
time folder is written.  The runs have FOAM_SIGFPE set: a floating-point
exception would kill them by a signal (a negative return code).

The words are searched in the FatalError's own text (fc.fatal_error); the
cases are numbered, so that their paths hold none of them."""
import os
import random
import re
import shutil

from testlib import coupledcase as cc  # noqa: E402
from testlib import foamcase as fc  # noqa: E402
from testlib import ibmcase as ic  # noqa: E402

RES = 4                 # cells per D = 1
L = (4.0, 4.0, 4.0)
DC = 1.0 / RES          # Delta_c: one grid spacing


def set_vector(case, time, field, k, value):
    """Set particle k's vector in <time>/lagrangian/particles/<field> (the
    list rewritten one vector a line)."""
    path = os.path.join(case, time, "lagrangian", "particles", field)
    with open(path) as f:
        text = f.read()
    m = re.search(r"^(\d+)\s*\((.*?)\)\s*$(?=\s*(//|\Z))", text, re.M | re.S)
    rows = re.findall(r"\(([^()]*)\)", m.group(2))
    assert len(rows) == int(m.group(1)), (path, len(rows))
    rows[k] = "%.17g %.17g %.17g" % tuple(value)
    body = "%d\n(\n%s\n)\n" % (len(rows), "\n".join("(%s)" % r for r in rows))
    with open(path, "w") as f:
        f.write(text[:m.start()] + body + text[m.end():])


def get_vectors(case, time, field):
    return ic.read_cloud_field(case, time, field)


def run_bad(chk, name, case, words):
    """Run ibmDemFoam in case: it must stop with a FatalError naming words
    and write no time folder; prints the message."""
    fatal = fc.run_refused(chk, name, case, ["ibmDemFoam"], words, times_only=True)
    print("  %s:\n    %s" % (name, "\n    ".join(fatal.strip().split("\n")[1:8])))
    return fatal


def restart_state():
    """Three spheres in a channel (walls in y), run 4 steps: the state at
    its last time is the one the bad cases edit."""
    ratio, ga = 2.5, 10.0
    nu, g = 1.0 / ga, 1.0 / (ratio - 1)
    dt = 0.02
    spheres = [(1.0, 0.5 + DC, 1.0, 1.0), (3.0, 0.5 + DC, 3.0, 1.0), (2.0, 2.5, 2.0, 1.0)]
    n = tuple(int(L[i] * RES) for i in range(3))
    case = cc.sphere_box("test-badState-00", n, L, spheres, nu, ratio, 1.0, (0, -g, 0),
                         4, dt, 4, patches=fc.channel_patches())
    cc.run(case)
    return case, cc.written_times(case)[-1][1], 4 * dt


def continued(source, name, time, t_end):
    """A copy of the finished case that would run 4 steps more and write."""
    case = os.path.join(fc.WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(source, case)
    path = os.path.join(case, "system", "controlDict")
    with open(path) as f:
        text = f.read()
    text = re.sub(r"endTime [^;]*;", "endTime %r;" % (2 * t_end), text)
    with open(path, "w") as f:
        f.write(text)
    for f in os.listdir(case):
        if f.startswith("log."):
            os.remove(os.path.join(case, f))
    return case


def runaway():
    """A periodic box of a uniform stream with noise at a fixed deltaT: the
    stream's Courant number 1.6 is above the limit of the default
    convection fourthOrder (1.26), the noise grows until the Courant number
    passes 2 maxCo = 2.5."""
    n, Lb = (8, 8, 8), (1.0, 1.0, 1.0)
    h = Lb[0] / n[0]
    patches = ic.periodic_patches()
    rnd = random.Random(3)
    cells = [(1.0 + 0.1 * rnd.uniform(-1, 1), 0.1 * rnd.uniform(-1, 1), 0.1 * rnd.uniform(-1, 1))
             for _ in range(n[0] * n[1] * n[2])]
    dt = 1.6 * h / 1.0
    case = fc.new_case("test-badState-03")
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, Lb, patches))
    fc.write(case, "system/controlDict", fc.control_dict(
        400 * dt, dt, 200, "adjustTimeStep no; maxCo 1.25; progressInterval 100;",
        writeControl="timeStep"))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution("explicit", 1e-12, "FFT", "FFT", "cartesian"))
    fc.constant_dicts(case, 1e-5, ("gradP", (0, 0, 0)))
    fc.write(case, "0/U", cc.velocity_file(patches, fc.vector_list(cells)),
             "volVectorField")
    _, body = fc.field_file("[0 2 -2 0 0 0 0]", "uniform 0", patches, "scalar")
    fc.write(case, "0/p", body, "volScalarField")
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def fringe_case():
    """A sphere at rest whose roma3 support (radius + 1.5 h) reaches a
    fringe region 0.2 D beyond its surface."""
    ratio, ga = 2.5, 10.0
    nu, g = 1.0 / ga, 1.0 / (ratio - 1)
    n = tuple(int(L[i] * RES) for i in range(3))
    case = cc.sphere_box("test-badState-04", n, L, [(2.0, 2.0, 2.0, 1.0)], nu, ratio, 1.0,
                         (0, -g, 0), 4, 0.02, 4, patches=fc.channel_patches())
    fc.write(case, "constant/fringeProperties",
             "active yes; direction 1; start 2.7; length 1.0; rampLength 0.3; U (0 0 0);\n")
    return case


def main():
    chk = fc.Check("badState")
    source, last, t_end = restart_state()
    x = get_vectors(source, last, "centre")

    case = continued(source, "test-badState-01", last, t_end)
    set_vector(case, last, "centre", 0, (x[0][0], -0.5, x[0][2]))
    run_bad(chk, "particle below the wall", case,
            ["index 0", "id", "outside the walls", "y = 0", last + "/lagrangian/particles"])

    case = continued(source, "test-badState-02", last, t_end)
    set_vector(case, last, "centre", 1, x[2])
    run_bad(chk, "two particles at one centre", case,
            ["overlap by 1", "4 Delta_c", "Delta_c = 0.25", last + "/lagrangian/particles"])

    run_bad(chk, "runaway fixed step", runaway(),
            ["Courant number", "twice maxCo", "fixed deltaT", "cell", "lower maxCo", "deltaT"])

    run_bad(chk, "sphere in the fringe", fringe_case(),
            ["fringe region", "index 0", "(2 2 2)", "roma3", "from 2.7", "periodic over 0 to 4",
             "constant/fringeProperties"])
    chk.done()


if __name__ == "__main__":
    main()
