# SPDX-License-Identifier: GPL-3.0-or-later
"""The FFT Poisson solver (solver FFT in fvSolution) against converged
iterative solutions of the same matrix, serial and parallel.

Random right-hand sides (a function of the global cell index only) on
non-cubic cells: walls in y with odd and even counts, fully periodic 3D, 2D
with an empty direction.  Checks: the FFT residual is at round-off; the FFT
solution equals PCG and GAMG converged to 1e-12 (to 1e-8 relative, which
their own convergence allows); decomposed runs give the serial FFT
solution to 1e-12: splits in x only and in z only (the pencil path, one
exchange each way), with rank counts that do not divide the wavenumber
counts, odd and even counts in the transformed directions, periodic y, and
more ranks than wavenumbers (2D); splits in y with walls in y (the layer
path, the y solve split over the ranks): 2, 3 and 4 ranks, ranks of one
plane (all of them separators), 2D; splits in x or z and y with walls (the
pencil path with the layer solves); and splits in y with periodic y and
the other mixed splits (the slab path); each run takes the path its split should; matrices that are
not the uniform constant-coefficient operators are refused with a clear
message.
"""
import re
import shutil

from testlib import foamcase as fc

SOLVERS = """solvers
{
    FFT  { solver FFT; tolerance 0; relTol 0; }
    GAMG { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0; maxIter 2000; }
    PCG  { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; maxIter 10000; }
}
RK3 { viscousScheme crankNicolson; operators generic; pRefCell 0; pRefValue 0; }
"""
LIBS = 'libs ("libfftPoisson.so");\nDebugSwitches { poissonFFT 1; }'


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
    path = re.search(r"poissonFFT: (slab path|pencil path, split in .(?: and y)?|"
                     r"layer path, split in y)", proc.stdout)
    return res, diff, path.group(1) if path else None


def rel(a, b):
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)


def main():
    check = fc.Check("fftPoisson")
    box = fc.periodic_box_patches(z="cyclic")
    geometries = [
        ("channel", (32, 24, 16), (2.0, 1.2, 1.4), fc.channel_patches()),
        ("channelOdd", (15, 13, 6), (1.5, 1.0, 0.7), fc.channel_patches()),
        ("channelOddZ", (12, 10, 9), (1.2, 1.0, 0.9), fc.channel_patches()),
        ("periodic3D", (16, 12, 10), (1.0, 1.0, 1.0), box),
        ("periodic2D", (24, 20, 1), (1.0, 1.0, 0.1), fc.periodic_box_patches()),
        ("channel2D", (24, 12, 1), (2.0, 1.0, 0.1), fc.channel_patches(z="empty")),
        ("channelThin", (8, 4, 6), (1.0, 0.5, 0.75), fc.channel_patches()),
        ("channelNarrow", (4, 8, 1), (0.5, 1.0, 0.1), fc.channel_patches(z="empty")),
    ]
    # decomposePar gives box pieces only where the counts divide evenly.
    # Pencil path (x only, z only): the r2c direction's N/2 + 1 wavenumbers
    # over the ranks: channel (2 1 1) 9 over 2, (1 1 2) 17 over 2, (4 1 1)
    # 9 over 4; channelOdd (3 1 1) 4 over 3 with an odd c2c x, (1 1 2) and
    # (1 1 3) 8 over 2 and 3 (odd r2c x); channelOddZ odd r2c z (5 over 2,
    # 3, 4) and an odd c2c z (1 1 3); periodic3D periodic y; periodic2D and
    # channel2D one wavenumber (z is one cell) over 2, 3, 4 ranks: ranks that
    # own none, the singular mean mode on the last rank (with walls in y a
    # mean mode solved as any other breaks the Thomas algorithm).  Layer
    # path (y only, walls): channel 12, 8 and 6 planes per rank, channelOddZ
    # 5, channel2D 6 and 4, channelThin 2 and 1 (every rank a separator
    # but the top one, whose one plane is its interior).  Pencil path split
    # in y too (walls): channel (2 2 1), (2 3 1) in x and (1 2 2) in z,
    # channelOddZ an odd r2c z, channel2D one wavenumber over two groups
    # (a rank pair without lines), channelThin (1 2 3); channelNarrow 3
    # lines over 4 ranks (the first owns none: the mean mode is solved by
    # the second); (2 2 1) with
    # periodic y and (2 2 2) take the slab path
    splits = {
        "channel": ((2, 1, 1), (1, 2, 1), (1, 3, 1), (1, 4, 1), (1, 1, 2), (2, 2, 1),
                    (4, 1, 1), (2, 1, 2), (1, 2, 2), (2, 3, 1), (2, 2, 2)),
        "channelOdd": ((3, 1, 1), (1, 1, 2), (1, 1, 3)),
        "channelOddZ": ((2, 1, 1), (1, 2, 1), (3, 1, 1), (4, 1, 1), (1, 1, 3), (2, 2, 1)),
        "periodic3D": ((2, 1, 1), (1, 2, 1), (1, 1, 2), (2, 1, 2), (2, 2, 1)),
        "periodic2D": ((2, 1, 1), (3, 1, 1), (4, 1, 1), (1, 2, 1)),
        "channel2D": ((2, 1, 1), (3, 1, 1), (1, 2, 1), (1, 3, 1), (2, 2, 1)),
        "channelThin": ((1, 2, 1), (1, 4, 1), (1, 2, 3)),
        "channelNarrow": ((1, 4, 1),),
    }
    for name, n, L, patches in geometries:
        case = make(name, n, L, patches)
        res, diff, path = compare(case)
        check.that(path == "slab path", "%s: serial takes the slab path" % name)
        print("  %s %s: FFT residual %.1e, |FFT-PCG| %.1e, |FFT-GAMG| %.1e"
              % (name, n, res["FFT"], diff["PCG"], diff["GAMG"]))
        check.that(res["FFT"] < 1e-12, "%s: FFT residual at round-off" % name)
        check.that(diff["PCG"] < 1e-8 and diff["GAMG"] < 1e-8,
                   "%s: FFT equals PCG and GAMG converged to 1e-12" % name)

        serial = fc.read_internal(case, "0", "psi_FFT")
        for parts in splits[name]:
            assert all(c % p == 0 for c, p in zip(n, parts)), (name, parts)
            nproc = parts[0] * parts[1] * parts[2]
            tag = "%d%d%d" % parts
            pcase = case + "-" + tag
            shutil.rmtree(pcase, ignore_errors=True)
            shutil.copytree(case, pcase)
            fc.write(pcase, "system/decomposeParDict",
                     "numberOfSubdomains %d;\nmethod hierarchical;\ncoeffs { n (%d %d %d); }\n"
                     % ((nproc,) + parts))
            fc.run(pcase, ["decomposePar", "-force"], "decomposePar")
            res, diff, path = compare(pcase, np=nproc, solvers="(FFT PCG)")
            walls = name not in ("periodic3D", "periodic2D")
            px, py, pz = parts
            expect = ("pencil path, split in x" if (py, pz) == (1, 1) else
                      "pencil path, split in z" if (px, py) == (1, 1) else
                      "slab path" if not walls or (px > 1 and pz > 1) else
                      "layer path, split in y" if (px, pz) == (1, 1) else
                      "pencil path, split in x and y" if pz == 1 else
                      "pencil path, split in z and y")
            check.that(path == expect, "%s %s: the %s (%s)" % (name, tag, expect, path))
            fc.run(pcase, ["reconstructPar", "-withZero", "-fields", "(psi_FFT)"], "reconstructPar")
            d = rel(serial, fc.read_internal(pcase, "0", "psi_FFT"))
            print("  %s on %d ranks (%s): |parallel-serial| %.1e, |FFT-PCG| %.1e, FFT residual %.1e"
                  % (name, nproc, tag, d, diff["PCG"], res["FFT"]))
            check.that(d < 1e-12, "%s %s: parallel FFT equals serial to 1e-12" % (name, tag))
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
