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
    const poissonFFT& fft,
    label& refCell,
    scalar& refExcess
) const
{
    const lduMatrix& A = matrix();
    const labelUList& l = A.lduAddr().lowerAddr();
    const labelUList& u = A.lduAddr().upperAddr();
    const scalarField& upper = A.upper();
    const scalarField& diag = A.diag();
    const labelList& faceDir = fft.faceDirections();
    const labelList& patchDir = fft.patchDirections();

    // Off-diagonal coefficient of each connection, by direction
    scalarField rowSum(diag);
    vector cMax(vector::uniform(-GREAT)), cMin(vector::uniform(GREAT));

    forAll(upper, facei)
    {
        const scalar c = upper[facei];
        const label d = faceDir[facei];
        cMax[d] = max(cMax[d], c);
        cMin[d] = min(cMin[d], c);
        rowSum[l[facei]] += c;
        rowSum[u[facei]] += c;
    }
    if (!A.symmetric() && max(mag(A.lower() - upper)) > stencilTol*max(mag(upper)))
    {
        cMin = vector::uniform(-GREAT);
    }
    forAll(interfaces_, patchi)
    {
        if (!interfaces_.set(patchi))
        {
            continue;
        }
        const labelUList& fc = interfaces_[patchi].interface().faceCells();
        const scalarField& bou = interfaceBouCoeffs_[patchi];
        const label d = patchDir[patchi];
        forAll(fc, facei)
        {
            // Amul subtracts the coupled coefficients
            const scalar c = -bou[facei];
            cMax[d] = max(cMax[d], c);
            cMin[d] = min(cMin[d], c);
            rowSum[fc[facei]] += c;
        }
    }

    reduce(cMax, maxOp<vector>());
    reduce(cMin, minOp<vector>());

    std::string bad;
    for (direction d = 0; d < 3; ++d)
    {
        if (cMax[d] < cMin[d])
        {
            cMax[d] = 0;     // no connections in d: one cell across
        }
        else if (cMin[d] <= 0 || cMax[d] - cMin[d] > stencilTol*cMax[d])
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
    const poissonFFT& fft = poissonFFT::New(*meshPtr);

    solverPerformance perf(typeName, fieldName_);

    label refCell;
    scalar refExcess;
    const vector coeffs(stencil(fft, refCell, refExcess));

    // Initial residual as OpenFOAM's solvers normalise it; with the usual
    // zero initial guess A psi = 0 and the norm is that of the source
    scalarField Apsi(psi.size(), Zero);
    scalar normFactor;
    const label comm = matrix().mesh().comm();
    if (gMax(mag(psi)()) > 0)
    {
        scalarField tmp(psi.size());
        matrix_.Amul(Apsi, psi, interfaceBouCoeffs_, interfaces_, cmpt);
        normFactor = this->normFactor(psi, source, Apsi, tmp);
        perf.initialResidual() = gSumMag(scalarField(source - Apsi), comm)/normFactor;
    }
    else
    {
        normFactor = gSumMag(source, comm) + solverPerformance::small_;
        perf.initialResidual() = (normFactor - solverPerformance::small_)/normFactor;
    }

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
    perf.finalResidual() = gSumMag(scalarField(source - Apsi), comm)/normFactor;
    perf.nIterations() = 1;
    perf.checkConvergence(tolerance_, relTol_);

    return perf;
}


// ************************************************************************* //
