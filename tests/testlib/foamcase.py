# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the test suite: write small OpenFOAM cases, run tools, read fields.

Pure standard-library Python, so that the suite runs wherever the build does.
"""
import math
import os
import re
import shutil
import subprocess
import time

# the readers the tutorials' scripts share, as fc.read_internal, ...
from ibmDem.fields import l2_relative, latest_time, read_internal  # noqa: F401

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# tests/run gives each test a folder of its own (tests side by side never
# share a case); run by hand, the cases go to tests/work
WORK = os.path.abspath(os.environ.get("IBMDEM_TEST_WORK") or os.path.join(PROJECT, "tests", "work"))


def project_path(path):
    """A path as written to a result file: relative to the repository when it
    lies inside it (results name no folder of the machine they ran on)."""
    if path and os.path.isabs(path) and \
            os.path.commonpath([PROJECT, os.path.abspath(path)]) == PROJECT:
        return os.path.relpath(path, PROJECT)
    return path

HEADER = """FoamFile
{{
    version 2.0;
    format ascii;
    class {cls};
    object {obj};
}}
"""


def copy_tutorial(source, case):
    """Copy a tutorial's own files (those git tracks; all of them outside a
    checkout) to case, leaving out the results of a run in the source (the
    README's demo runs there); return the copy's whole tree (case_tree):
    what Allclean must leave."""
    shutil.rmtree(case, ignore_errors=True)
    r = subprocess.run(["git", "ls-files", "."], cwd=source, stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    files = r.stdout.split() if r.returncode == 0 and r.stdout.strip() else None
    if files is None:
        shutil.copytree(source, case)
        return case_tree(case)
    for f in files:
        os.makedirs(os.path.join(case, os.path.dirname(f)), exist_ok=True)
        shutil.copy2(os.path.join(source, f), os.path.join(case, f))
    return case_tree(case)


def case_tree(case):
    """The relative paths of every file and every empty folder under case,
    sorted (folders end in '/'): a leftover anywhere, in constant/ or
    system/ as well as at the top, changes it."""
    out = []
    for root, dirs, files in os.walk(case):
        rel = os.path.relpath(root, case)
        out += [os.path.normpath(os.path.join(rel, f)) for f in files]
        if not dirs and not files and rel != ".":
            out.append(rel + "/")
    return sorted(out)


def allclean_restores(check, case, own, what="Allclean restores the case"):
    """Run the case's Allclean; the check holds when it leaves exactly the
    tree own (copy_tutorial's), naming what is left over or missing."""
    subprocess.run(["./Allclean"], cwd=case, stdout=subprocess.DEVNULL,
                   stderr=subprocess.STDOUT)
    left = case_tree(case)
    extra = sorted(set(left) - set(own))
    missing = sorted(set(own) - set(left))
    check.that(not extra and not missing, "%s: %d files as copied%s%s" % (
        what, len(own), "; left over %s" % extra[:8] if extra else "",
        "; missing %s" % missing[:8] if missing else ""))


def write(case, rel, body, cls="dictionary"):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, obj=os.path.basename(rel)) + body)


def new_case(name):
    case = os.path.join(WORK, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    return case


class RunError(Exception):
    pass


def run(case, cmd, log, np=1, check=True, env=None):
    """Run an OpenFOAM command in case (in parallel when np > 1), with the
    variables env added to the environment; return its output."""
    if np > 1:
        cmd = ["mpirun", "-np", str(np)] + cmd + ["-parallel"]
    start = time.time()
    env = dict(os.environ, PWD=os.path.abspath(case), **(env or {}))
    proc = subprocess.run(cmd, cwd=case, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(case, "log." + log), "w") as f:
        f.write(proc.stdout)
    if check and proc.returncode != 0:
        raise RunError("%s failed (exit %d) in %s:\n%s" % (
            " ".join(cmd), proc.returncode, case, proc.stdout[-3000:]))
    proc.wall = time.time() - start
    return proc


def block_mesh_dict(n, L, patches, grading=(1, 1, 1), origin=(0, 0, 0)):
    """One box block [origin, origin + L]; patches maps side ('xmin', ...)
    to (name, type)."""
    x0, y0, z0 = origin
    x1, y1, z1 = (origin[d] + L[d] for d in range(3))
    verts = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
             (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    sides = {"xmin": "(0 4 7 3)", "xmax": "(1 2 6 5)", "ymin": "(0 1 5 4)",
             "ymax": "(3 7 6 2)", "zmin": "(0 3 2 1)", "zmax": "(4 5 6 7)"}
    partner = {"xmin": "xmax", "xmax": "xmin", "ymin": "ymax", "ymax": "ymin",
               "zmin": "zmax", "zmax": "zmin"}
    bnd = []
    for side, (name, typ) in patches.items():
        extra = ""
        if typ == "cyclic":
            extra = " neighbourPatch %s;" % patches[partner[side]][0]
        bnd.append("    %s { type %s;%s faces (%s); }" % (name, typ, extra, sides[side]))
    return ("vertices (%s);\n" % " ".join("(%r %r %r)" % v for v in verts)
            + "blocks ( hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (%r %r %r) );\n"
            % (tuple(n) + tuple(grading))
            + "boundary (\n%s\n);\n" % "\n".join(bnd))


def channel_patches(top="wall", z="cyclic"):
    """Periodic x, wall bottom, wall or slip top, cyclic or empty z."""
    return {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
            "ymin": ("bottom", "wall"), "ymax": ("top", "wall" if top == "wall" else "patch"),
            "zmin": ("zmin", z), "zmax": ("zmax", z)}


def control_dict(endTime, deltaT, writeInterval=None, extra="", application="ibmDemFoam",
                 writeControl="adjustableRunTime"):
    w = writeInterval if writeInterval is not None else endTime
    return """application {app};
startFrom latestTime; startTime 0; stopAt endTime; endTime {end!r};
deltaT {dt!r}; writeControl {wc}; writeInterval {w!r};
purgeWrite 0; writeFormat ascii; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 12; runTimeModifiable false;
libs ("libfftPoisson.so");
{extra}
""".format(app=application, end=endTime, dt=deltaT, w=w, extra=extra, wc=writeControl)


FV_SCHEMES = """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes { default orthogonal; }
"""


def fv_solution(viscous="crankNicolson", p_tol=1e-12, p_solver="PCG", u_solver="PCG",
                operators="generic", convection=None):
    """convection: the cartesian path's RK3 convection (None: the default)."""
    psolver = {
        "PCG": "solver PCG; preconditioner DIC;",
        "GAMG": "solver GAMG; smoother GaussSeidel;",
        "FFT": "solver FFT;",
    }[p_solver]
    return """solvers
{
    p { %s tolerance %r; relTol 0; maxIter 5000; }
    U { %s tolerance 1e-14; relTol 0; }
}
RK3 { viscousScheme %s; operators %s; pRefCell 0; pRefValue 0;%s }
""" % (psolver, p_tol, {"PCG": "solver PCG; preconditioner DIC;", "FFT": "solver FFT;"}[u_solver],
       viscous, operators, " convection %s;" % convection if convection else "")


def field_file(dims, value, patches, kind="vector"):
    """A uniform volField with the boundary types for each patch type."""
    cls = "volVectorField" if kind == "vector" else "volScalarField"
    bf = []
    for name, typ in patches.values():
        if typ in ("cyclic", "empty"):
            bf.append("    %s { type %s; }" % (name, typ))
        elif kind == "vector" and typ == "wall":
            bf.append("    %s { type noSlip; }" % name)
        elif kind == "vector":
            bf.append("    %s { type slip; }" % name)
        else:
            bf.append("    %s { type zeroGradient; }" % name)
    body = "dimensions %s;\ninternalField %s;\nboundaryField\n{\n%s\n}\n" % (
        dims, value, "\n".join(bf))
    return cls, body


def write_fields(case, patches, U="uniform (0 0 0)"):
    cls, body = field_file("[0 1 -1 0 0 0 0]", U, patches, "vector")
    write(case, "0/U", body, cls)
    cls, body = field_file("[0 2 -2 0 0 0 0]", "uniform 0", patches, "scalar")
    write(case, "0/p", body, cls)


def vector_list(values):
    return "nonuniform List<vector>\n%d\n(\n%s\n)" % (
        len(values), "\n".join("(%.17g %.17g %.17g)" % tuple(v) for v in values))


def nearest_image(a, b, L, periodic=(0, 2)):
    """b - a, its periodic components (x and z of the channels) taken to the nearest image."""
    d = [q - p for p, q in zip(a, b)]
    for k in periodic:
        d[k] -= L[k] * round(d[k] / L[k])
    return d


def cell_centres(n, L):
    """Cell centres of a single-block mesh in blockMesh order (x fastest)."""
    h = [L[d] / n[d] for d in range(3)]
    return [((i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2])
            for k in range(n[2]) for j in range(n[1]) for i in range(n[0])]


def order(errors, ratio=2.0):
    return [math.log(errors[i] / errors[i + 1]) / math.log(ratio)
            for i in range(len(errors) - 1)]


class Check:
    """Collects named assertions; a test passes when all of them hold."""

    def __init__(self, name):
        self.name = name
        self.failed = 0

    def that(self, ok, what):
        print("  %s %s" % ("ok  " if ok else "FAIL", what), flush=True)
        self.failed += 0 if ok else 1

    def done(self):
        raise SystemExit(1 if self.failed else 0)


def scalar_list(values):
    return "nonuniform List<scalar>\n%d\n(\n%s\n)" % (
        len(values), "\n".join("%.17g" % v for v in values))


def periodic_box_patches(z="empty"):
    return {"xmin": ("xmin", "cyclic"), "xmax": ("xmax", "cyclic"),
            "ymin": ("ymin", "cyclic"), "ymax": ("ymax", "cyclic"),
            "zmin": ("zmin", z), "zmax": ("zmax", z)}


def constant_dicts(case, nu, driving):
    """transportProperties and drivingForceProperties; driving is
    ('flowRate', Ubar) or ('gradP', (gx, gy, gz))."""
    write(case, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] %r;\n" % nu)
    kind, value = driving
    if kind == "flowRate":
        body = ("type constantFlowRate;\n"
                "constantFlowRateCoeffs { direction (1 0 0); Ubar %r; }\n" % value)
    else:
        body = ("type constantPressureGradient;\n"
                "constantPressureGradientCoeffs { gradP (%r %r %r); }\n" % tuple(value))
    write(case, "constant/drivingForceProperties", body)


def channel_case(name, n, L, top="wall", nu=1.0, Ubar=1.0, endTime=1.0, deltaT=0.01,
                 viscous="crankNicolson", U0=None, control="", writeInterval=None,
                 p_tol=1e-12, p_solver="PCG", decomposition=None, u_solver="PCG",
                 operators="generic", convection=None):
    """A periodic channel ibmDemFoam case, meshed; U0(x, y, z) -> initial velocity."""
    patches = channel_patches(top=top)
    case = new_case(name)
    write(case, "system/blockMeshDict", block_mesh_dict(n, L, patches))
    write(case, "system/controlDict", control_dict(endTime, deltaT, writeInterval, control))
    write(case, "system/fvSchemes", FV_SCHEMES)
    write(case, "system/fvSolution", fv_solution(viscous, p_tol, p_solver, u_solver, operators,
                                                  convection))
    constant_dicts(case, nu, ("flowRate", Ubar))
    U = "uniform (0 0 0)"
    if U0 is not None:
        U = vector_list([U0(*c) for c in cell_centres(n, L)])
    write_fields(case, patches, U=U)
    if decomposition:
        method, parts = decomposition
        nproc = parts[0] * parts[1] * parts[2]
        write(case, "system/decomposeParDict",
              "numberOfSubdomains %d;\nmethod %s;\ncoeffs { n (%d %d %d); }\n"
              % ((nproc, method) + tuple(parts)))
    run(case, ["blockMesh"], "blockMesh")
    return case


def perturbed_channel_flow(Ly, Lx, Lz, amp=0.2):
    """Parabolic profile plus a smooth 3D perturbation; not divergence-free."""
    def U0(x, y, z):
        s = math.sin(math.pi * y / Ly)
        return (1.5 * 4 * y * (Ly - y) / Ly ** 2 + amp * s * math.cos(2 * math.pi * z / Lz),
                amp * s * math.sin(2 * math.pi * x / Lx),
                amp * s * math.cos(2 * math.pi * x / Lx))
    return U0


def log_values(case, log, pattern):
    """All floats captured by the regex's first group in log.<log>."""
    with open(os.path.join(case, "log." + log)) as f:
        return [float(m) for m in re.findall(pattern, f.read())]


def fatal_error(output):
    """The text of the first FatalError in a run's output, from its 'FOAM
    FATAL' line to its end, without the lines that locate it in the source
    ('From function', 'in file': they name code, not the input); '' when
    there is none.  The run's banner (which holds the case path) is left
    out, so words searched here must come from the error itself."""
    m = re.search(r"^.*FOAM FATAL (IO )?ERROR.*$", output, re.M)
    if not m:
        return ""
    end = re.search(r"^FOAM (exiting|aborting)", output[m.start():], re.M)
    text = output[m.start():m.start() + end.end()] if end else output[m.start():]
    return "\n".join(l for l in text.split("\n")
                     if not re.match(r"\s+(From |in file )", l))


def missing_words(text, words):
    """The words that text does not hold as whole words: where a word
    begins or ends with a letter, digit or '_', the character beside it
    in text must not be one ('nPass' is not in 'nPasses', 'coupled' not
    in 'coupledd').  A word ending in a number matches the same number
    written to more digits ('by 0.2' is in 'by 0.20000000000000001', the
    17 digits of writePrecision, but not in 'by 0.25')."""
    def found(w):
        lead = r"(?<!\w)" if re.match(r"\w", w[:1]) else ""
        num = re.search(r"\d+(\.\d+)?$", w)
        if not num:
            tail = r"(?!\w)" if re.match(r"\w", w[-1:]) else ""
            return re.search(lead + re.escape(w) + tail, text) is not None
        pattern = (lead + re.escape(w[:num.start()])
                   + r"(\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)(?!\w)")
        return any(float(m.group(1)) == float(num.group())
                   for m in re.finditer(pattern, text))
    return [w for w in words if not found(w)]


def run_refused(check, name, case, cmd, words, times_only=False, log=None):
    """Run cmd in case (with floating-point traps on, FOAM_SIGFPE): it must
    stop with a FatalError, by an exit code and not a signal, whose text
    names every word as a whole word (missing_words), and leave every file
    as it was (its log, log.<log> or log.<cmd[0]>, aside; with times_only,
    write no time folder).  Returns the FatalError's text."""
    assert not [w for w in words if w in case], (case, words)
    log = log or cmd[0]
    before = tree(case, skip=("log." + log,))
    proc = run(case, cmd, log, check=False, env={"FOAM_SIGFPE": "1"})
    fatal = fatal_error(proc.stdout)
    missing = missing_words(fatal, words)
    check.that(proc.returncode > 0 and fatal and not missing,
               "%s: FatalError (exit %d) naming %s%s" % (
                   name, proc.returncode, words, " (missing %s)" % missing if missing else ""))
    after = tree(case, skip=("log." + log,))
    changed = sorted(set(before) ^ set(after)
                     | {f for f in before if f in after and before[f] != after[f]})
    if times_only:
        changed = [f for f in changed if re.match(r"[0-9.e+-]+/", f)]
    check.that(not changed, "%s: %s%s" % (
        name, "no time folder written" if times_only else "nothing written or removed",
        " (changed: %s)" % changed[:6] if changed else ""))
    return fatal


def tree(case, skip=()):
    """{relative path: contents} of every file under case except the names in
    skip: compared before and after a run, it shows what the run wrote."""
    out = {}
    for root, _, files in os.walk(case):
        for name in files:
            rel = os.path.relpath(os.path.join(root, name), case)
            if rel not in skip:
                with open(os.path.join(root, name), "rb") as f:
                    out[rel] = f.read()
    return out
