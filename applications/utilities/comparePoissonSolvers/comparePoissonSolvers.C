// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    comparePoissonSolvers

Description
    Solve one constant-coefficient Poisson problem, laplacian(psi) = b with
    zeroGradient walls and a reference cell, with several fvSolution solver
    entries, and report each one's time per solve and its difference to the
    first.  The right-hand side is pseudo-random, a function of the global
    (i,j,k) only, so serial and decomposed runs solve the same problem.
    Each solution is written as psi_<entry> for comparison across runs.

Usage
    \verbatim
    comparePoissonSolvers -solvers '(FFT GAMG)' [-repeat 5] [-seed 1]
        [-variableCoefficient]
    \endverbatim
    with, in system/fvSolution,
    \verbatim
    solvers
    {
        FFT  { solver FFT; tolerance 0; relTol 0; }
        GAMG { solver GAMG; smoother GaussSeidel; tolerance 1e-12; relTol 0; }
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "clockTime.H"
#include "platformTuning.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Compare Poisson solvers on one random problem");
    argList::addOption("solvers", "list", "fvSolution solver entries to use");
    argList::addOption("repeat", "N", "timed solves per solver (default 3)");
    argList::addOption("seed", "N", "seed of the right-hand side (default 1)");
    argList::addBoolOption
    (
        "variableCoefficient",
        "laplacian(gamma, psi) with a spatially varying gamma"
    );
    argList::noFunctionObjects();

    platformTuning::keepLargeAllocations();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const wordList entries(args.getList<word>("solvers"));
    const label nRepeat = args.getOrDefault<label>("repeat", 3);
    const label seed = args.getOrDefault<label>("seed", 1);

    const cartesianGrid& grid = cartesianGrid::New(mesh);
    const labelVector& N = grid.nCells();

    volScalarField psi
    (
        IOobject("psi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        "zeroGradient"
    );

    // Right-hand side from the global index: the same in any decomposition
    scalarField b(mesh.nCells());
    forAll(b, celli)
    {
        const labelVector ijk(grid.ijk(celli));
        uint64_t h = uint64_t(ijk.x() + N.x()*(ijk.y() + N.y()*ijk.z()) + 1)
            *6364136223846793005ULL + uint64_t(seed)*1442695040888963407ULL;
        h ^= h >> 29; h *= 0xbf58476d1ce4e5b9ULL; h ^= h >> 32;
        b[celli] = scalar(h % 1000003)/1000003.0 - 0.5;
    }
    b -= gAverage(b);

    // Unit coefficient, or one that varies in x (not an FFT problem)
    surfaceScalarField gamma
    (
        IOobject("gamma", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0)
    );
    if (args.found("variableCoefficient"))
    {
        gamma.primitiveFieldRef() =
            1 + 0.5*sin(mesh.Cf().primitiveField().component(vector::X));
    }

    PtrList<volScalarField> solutions(entries.size());
    forAll(entries, solveri)
    {
        const dictionary& controls = mesh.solverDict(entries[solveri]);
        List<scalar> times(nRepeat);
        solverPerformance perf;
        for (label r = 0; r < nRepeat; ++r)
        {
            psi = dimensionedScalar(dimless, Zero);
            fvScalarMatrix psiEqn(fvm::laplacian(gamma, psi));
            psiEqn.source() = -b*mesh.V();
            psiEqn.setReference(Pstream::master() ? 0 : -1, 0);
            clockTime timer;
            perf = psiEqn.solve(controls);
            times[r] = timer.elapsedTime();
        }
        Foam::sort(times);
        const scalar median = times[nRepeat/2];
        Info<< "solver " << entries[solveri]
            << " seconds/solve " << median
            << " ns/cell " << 1e9*median/returnReduce(mesh.nCells(), sumOp<label>())
            << " iterations " << perf.nIterations()
            << " finalResidual " << perf.finalResidual() << endl;

        solutions.set
        (
            solveri,
            new volScalarField
            (
                IOobject
                (
                    "psi_" + entries[solveri],
                    runTime.timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                psi
            )
        );
        solutions[solveri].write();

        if (solveri > 0)
        {
            const scalar diff =
                gMax(mag(psi.primitiveField() - solutions[0].primitiveField()))
               /gMax(mag(solutions[0].primitiveField()));
            Info<< "difference " << entries[solveri] << " " << entries[0]
                << " " << diff << endl;
        }
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
