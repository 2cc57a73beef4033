"""The FFT Poisson solver (solver FFT in fvSolution) against converged
iterative solutions of the same matrix, serial and parallel.

Random right-hand sides (a function of the global cell index only) on
non-cubic cells: walls in y with odd and even counts, fully periodic 3D, 2D
with an empty direction.  Checks: the FFT residual is at round-off; the FFT
solution equals PCG and GAMG converged to 1e-12 (to 1e-8 relative, which
their own convergence allows); decomposed runs (x, y, z splits and 4 ranks)
give the serial FFT solution to 1e-10; matrices that are not the uniform
constant-coefficient operators are refused with a clear message.
"""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import foamcase as fc

SOLVERS = """solvers
{
    FFT  { solver FFT; tolerance 0; relTol 0; }
    GAMG { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0; maxIter 2000; }
    PCG  { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; maxIter 10000; }
}
RK3 { viscousScheme crankNicolson; operators generic; pRefCell 0; pRefValue 0; }
"""
LIBS = 'libs ("libfftPoisson.so");'


def make(name, n, L, patches):
    case = fc.new_case("fft-" + name)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(1, 1, extra=LIBS))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", SOLVERS)
    fc.run(case, ["blockMesh"], "blockMesh")
    return case


def compare(case, np=1, solvers="(FFT PCG GAMG)"):
    proc = fc.run(case, ["comparePoissonSolvers", "-solvers", solvers], "compare%d" % np, np=np)
    res = {m.group(1): float(m.group(2)) for m in
           re.finditer(r"solver (\S+) seconds/solve \S+ ns/cell \S+ iterations \S+ finalResidual (\S+)", proc.stdout)}
    diff = {m.group(1): float(m.group(2)) for m in
            re.finditer(r"difference (\S+) FFT (\S+)", proc.stdout)}
    return res, diff


def rel(a, b):
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)


def main():
    check = fc.Check("fftPoisson")
    box = fc.periodic_box_patches(z="cyclic")
    geometries = [
        ("channel", (32, 24, 16), (2.0, 1.2, 1.4), fc.channel_patches()),
        ("channelOdd", (15, 13, 6), (1.5, 1.0, 0.7), fc.channel_patches()),
        ("periodic3D", (16, 12, 10), (1.0, 1.0, 1.0), box),
        ("periodic2D", (24, 20, 1), (1.0, 1.0, 0.1), fc.periodic_box_patches()),
    ]
    for name, n, L, patches in geometries:
        case = make(name, n, L, patches)
        res, diff = compare(case)
        print("  %s %s: FFT residual %.1e, |FFT-PCG| %.1e, |FFT-GAMG| %.1e"
              % (name, n, res["FFT"], diff["PCG"], diff["GAMG"]))
        check.that(res["FFT"] < 1e-12, "%s: FFT residual at round-off" % name)
        check.that(diff["PCG"] < 1e-8 and diff["GAMG"] < 1e-8,
                   "%s: FFT equals PCG and GAMG converged to 1e-12" % name)

        if name not in ("channel", "channelOdd"):
            continue
        serial = fc.read_internal(case, "0", "psi_FFT")
        # decomposePar gives box pieces only where the counts divide evenly
        splits = (((2, 1, 1), 2), ((1, 2, 1), 2), ((1, 1, 2), 2), ((2, 2, 1), 4),
                  ((4, 1, 1), 4))
        for parts, nproc in [sp for sp in splits if all(c % p == 0 for c, p in zip(n, sp[0]))]:
            tag = "%d%d%d" % parts
            pcase = case + "-" + tag
            shutil.rmtree(pcase, ignore_errors=True)
            shutil.copytree(case, pcase)
            fc.write(pcase, "system/decomposeParDict",
                     "numberOfSubdomains %d;\nmethod hierarchical;\ncoeffs { n (%d %d %d); }\n"
                     % ((nproc,) + parts))
            fc.run(pcase, ["decomposePar", "-force"], "decomposePar")
            res, diff = compare(pcase, np=nproc, solvers="(FFT PCG)")
            fc.run(pcase, ["reconstructPar", "-withZero", "-fields", "(psi_FFT)"], "reconstructPar")
            d = rel(serial, fc.read_internal(pcase, "0", "psi_FFT"))
            print("  %s on %d ranks (%s): |parallel-serial| %.1e, |FFT-PCG| %.1e" % (name, nproc, tag, d, diff["PCG"]))
            check.that(d < 1e-10, "%s %s: parallel FFT equals serial to 1e-10" % (name, tag))
            check.that(diff["PCG"] < 1e-8, "%s %s: parallel FFT equals parallel PCG" % (name, tag))

    # Refusals: a spatially varying coefficient, and a mesh with walls in x
    case = make("refuseVariable", (8, 8, 4), (1.0, 1.0, 1.0), fc.channel_patches())
    proc = fc.run(case, ["comparePoissonSolvers", "-solvers", "(FFT)", "-variableCoefficient"],
                  "compare", check=False)
    check.that(proc.returncode != 0 and "not a constant-coefficient" in proc.stdout
               and "Use GAMG or PCG" in proc.stdout,
               "variable-coefficient Laplacian refused with a clear message")
    walls = dict(fc.channel_patches(), xmin=("xmin", "wall"), xmax=("xmax", "wall"))
    case = make("refuseWalls", (8, 8, 4), (1.0, 1.0, 1.0), walls)
    proc = fc.run(case, ["comparePoissonSolvers", "-solvers", "(FFT)"], "compare", check=False)
    check.that(proc.returncode != 0 and "needs periodic (cyclic) x and z" in proc.stdout,
               "mesh with walls in x refused with a clear message")
    check.done()


if __name__ == "__main__":
    main()
