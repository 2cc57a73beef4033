/*---------------------------------------------------------------------------*\
    FFTSolver: direct FFT solve of the uniform Poisson stencil
\*---------------------------------------------------------------------------*/

#include "FFTSolver.H"
#include "poissonFFT.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(FFTSolver, 0);

    lduMatrix::solver::addsymMatrixConstructorToTable<FFTSolver>
        addFFTSolverSymMatrixConstructorToTable_;
}


namespace
{
    // Relative tolerance of the stencil checks
    const Foam::scalar stencilTol = 1e-9;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::FFTSolver::stencil
(
    const cartesianGrid& grid,
    label& refCell,
    scalar& refExcess
) const
{
    const lduMatrix& A = matrix();
    const labelUList& l = A.lduAddr().lowerAddr();
    const labelUList& u = A.lduAddr().upperAddr();
    const scalarField& upper = A.upper();
    const scalarField& diag = A.diag();
    const polyBoundaryMesh& patches =
        refCast<const fvMesh>(A.mesh().thisDb()).boundaryMesh();

    // Off-diagonal coefficient of each connection, with its direction
    scalarField rowSum(diag);
    vector cMax(Zero), cMin(vector::uniform(GREAT));
    auto add = [&](const label d, const scalar c)
    {
        cMax[d] = max(cMax[d], c);
        cMin[d] = min(cMin[d], c);
    };

    forAll(upper, facei)
    {
        const labelVector step(grid.ijk(u[facei]) - grid.ijk(l[facei]));
        const label d = step.x() ? 0 : (step.y() ? 1 : 2);
        add(d, upper[facei]);
        if (!A.symmetric() && mag(A.lower()[facei] - upper[facei]) > stencilTol*mag(upper[facei]))
        {
            add(d, -GREAT);
        }
        rowSum[l[facei]] += upper[facei];
        rowSum[u[facei]] += upper[facei];
    }
    forAll(interfaces_, patchi)
    {
        if (!interfaces_.set(patchi))
        {
            continue;
        }
        const labelUList& fc = interfaces_[patchi].interface().faceCells();
        const vector& n = patches[patchi].faceAreas()[0];
        const label d = findMax(cmptMag(n));
        forAll(fc, facei)
        {
            // Amul subtracts the coupled coefficients
            const scalar c = -interfaceBouCoeffs_[patchi][facei];
            add(d, c);
            rowSum[fc[facei]] += c;
        }
    }

    reduce(cMax, maxOp<vector>());
    reduce(cMin, minOp<vector>());

    std::string bad;
    for (direction d = 0; d < 3; ++d)
    {
        if (cMax[d] > 0 && cMax[d] - cMin[d] > stencilTol*cMax[d])
        {
            bad = "its coefficients in direction " + std::to_string(d)
                + " range from " + std::to_string(cMin[d]) + " to "
                + std::to_string(cMax[d]) + " (not one constant)";
        }
    }

    refCell = -1;
    refExcess = 0;
    label nRef = 0;
    forAll(rowSum, celli)
    {
        const scalar tol = stencilTol*mag(diag[celli]);
        if (mag(rowSum[celli]) > tol)
        {
            // setReference doubles the diagonal as it was before the
            // coupled-boundary part was added: one row with excess diagonal
            if (rowSum[celli]*diag[celli] > 0 && refCell < 0)
            {
                refCell = celli;
                refExcess = rowSum[celli];
                ++nRef;
            }
            else if (bad.empty())
            {
                bad = "the row of cell " + std::to_string(celli)
                    + " sums to " + std::to_string(rowSum[celli])
                    + ", not zero: a fixedValue boundary or a source term";
            }
        }
    }
    reduce(nRef, sumOp<label>());
    if (nRef > 1 && bad.empty())
    {
        bad = std::to_string(nRef) + " reference cells";
    }

    bool ok = bad.empty();
    reduce(ok, andOp<bool>());
    if (!ok)
    {
        FatalErrorInFunction
            << "The matrix of " << fieldName_ << " is not the uniform"
            << " Neumann/periodic Laplacian the FFT solver inverts: "
            << (bad.empty() ? std::string("see another processor") : bad).c_str()
            << ". Use GAMG or PCG for " << fieldName_ << " in fvSolution."
            << exit(FatalError);
    }

    return cMax;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::FFTSolver::FFTSolver
(
    const word& fieldName,
    const lduMatrix& matrix,
    const FieldField<Field, scalar>& interfaceBouCoeffs,
    const FieldField<Field, scalar>& interfaceIntCoeffs,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& solverControls
)
:
    lduMatrix::solver
    (
        fieldName,
        matrix,
        interfaceBouCoeffs,
        interfaceIntCoeffs,
        interfaces,
        solverControls
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solverPerformance Foam::FFTSolver::solve
(
    scalarField& psi,
    const scalarField& source,
    const direction cmpt
) const
{
    const fvMesh* meshPtr = dynamic_cast<const fvMesh*>(&matrix().mesh().thisDb());
    if (!meshPtr)
    {
        FatalErrorInFunction
            << "The FFT solver solves finite-volume matrices only ("
            << fieldName_ << ")" << exit(FatalError);
    }
    const cartesianGrid& grid = cartesianGrid::New(*meshPtr);
    const poissonFFT& fft = poissonFFT::New(*meshPtr);

    solverPerformance perf(typeName, fieldName_);

    label refCell;
    scalar refExcess;
    const vector coeffs(stencil(grid, refCell, refExcess));

    scalarField Apsi(psi.size()), tmp(psi.size());
    matrix_.Amul(Apsi, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    const scalar normFactor = this->normFactor(psi, source, Apsi, tmp);
    perf.initialResidual() = gSumMag(scalarField(source - Apsi), matrix().mesh().comm())/normFactor;

    // The reference row carries diag*value in the source: take it out
    // (the rest of the source sums to zero) and restore the level after
    scalarField b(source);
    scalar dRef = refCell >= 0 ? refExcess : 0;
    reduce(dRef, sumOp<scalar>());
    scalar value = 0;
    if (mag(dRef) > 0)
    {
        value = gSum(b)/dRef;
        if (refCell >= 0)
        {
            b[refCell] -= dRef*value;
        }
    }
    const scalar oldMean = gAverage(psi);

    fft.solve(coeffs, b, psi);

    scalar shift = oldMean;
    if (mag(dRef) > 0)
    {
        scalar psiRef = refCell >= 0 ? psi[refCell] : 0;
        reduce(psiRef, sumOp<scalar>());
        shift = value - psiRef;
    }
    psi += shift;

    matrix_.Amul(Apsi, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    perf.finalResidual() = gSumMag(scalarField(source - Apsi), matrix().mesh().comm())/normFactor;
    perf.nIterations() = 1;
    perf.checkConvergence(tolerance_, relTol_);

    return perf;
}


// ************************************************************************* //
