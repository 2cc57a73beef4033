# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the bed-analysis tests: cases with a written particle state,
the function objects in controlDict, and their column files."""
import math
import os

from testlib import foamcase as fc  # noqa: E402
from testlib import demcase as dc  # noqa: E402

PI = math.pi
CLOUD = """rhoP 2.5;
rhoF 1.0;
g (0 -1 0);
buoyancy yes;
nSubSteps auto;
contactModel linearSpringDashpot;
linearSpringDashpotCoeffs { forceRange 0.1; knByWeight 17000; epsD 0.3; muC 0.4; }
"""


def functions(entries):
    """A controlDict functions block; entries maps name -> (type, body)."""
    body = "".join(
        "    %s\n    {\n        type %s;\n        libs (\"libbedAnalysis.so\");\n"
        "        executeControl writeTime;\n        writeControl writeTime;\n%s    }\n"
        % (name, typ, "".join("        %s\n" % line for line in extra))
        for name, (typ, extra) in entries.items())
    return "functions\n{\n%s}\n" % body


def case(name, n, L, funcs, endTime=1.0, deltaT=1.0, writeInterval=None,
         periodic=("x", "z"), decompose=None, cloud=CLOUD):
    """A meshed demFoam case (tests/work/dem-bed-<name>) with the function
    objects funcs (see functions())."""
    c = dc.case("bed-" + name, n, L, cloud, endTime, deltaT, writeInterval,
                periodic=periodic, decompose=decompose)
    fc.write(c, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] 0.01;\n")
    fc.write(c, "system/controlDict",
             fc.control_dict(endTime, deltaT, writeInterval, application="demFoam",
                             extra=functions(funcs)))
    return c


def post_process(c, np=1, log="postProcess"):
    """Run the function objects over the written times (serial or np ranks)."""
    return fc.run(c, ["postProcess"], log, np=np)


def series(c, name, file):
    """Rows (lists of floats) of postProcessing/<name>/*/<file>.dat, by time;
    also the header line of the first file."""
    root = os.path.join(c, "postProcessing", name)
    rows, header = [], None
    for t in sorted(os.listdir(root), key=float):
        path = os.path.join(root, t, file + ".dat")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for line in f:
                if line.startswith("#"):
                    header = header or line
                elif line.strip():
                    rows.append([float(v) for v in line.split()])
    return rows, header


def sphere_volume(d):
    return PI / 6 * d ** 3


def write_state(c, particles, n, L, time="0"):
    """The particle state as demCloud writes it (the fields and the
    positions that decomposePar needs); n, L: the single-block mesh."""
    dc.write_state(c, particles, time=time)
    h = [L[d] / n[d] for d in range(3)]
    lines = []
    for p in particles:
        ijk = [min(n[d] - 1, max(0, int(p["x"][d] // h[d]))) for d in range(3)]
        lines.append("(%.17g %.17g %.17g) %d" % (tuple(p["x"]) + (
            ijk[0] + n[0] * (ijk[1] + n[1] * ijk[2]),)))
    fc.write(c, "%s/lagrangian/particles/positions" % time,
             "%d\n(\n%s\n)\n" % (len(lines), "\n".join(lines)), cls="Cloud<passiveParticle>")


def write_decomposed_state(c, particles, L, parts, time="0"):
    """The state of a 'simple' decomposition into parts boxes, each particle
    in the processor box holding its centre (decomposePar -force first, for
    the mesh)."""
    boxes = {}
    for i, p in enumerate(particles):
        b = [min(parts[d] - 1, int(p["x"][d] / (L[d] / parts[d]))) for d in range(3)]
        rank = b[0] + parts[0] * (b[1] + parts[1] * b[2])
        boxes.setdefault(rank, []).append(dict(p, id=i))
    for rank in range(parts[0] * parts[1] * parts[2]):
        mine = boxes.get(rank, [])
        proc = os.path.join(c, "processor%d" % rank)
        dc.write_state(proc, mine, time=time)
        fc.write(proc, "%s/lagrangian/particles/id" % time,
                 dc.field_text("labelField", [p["id"] for p in mine]), cls="labelField")

