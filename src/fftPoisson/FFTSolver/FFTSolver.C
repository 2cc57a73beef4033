// SPDX-License-Identifier: GPL-3.0-or-later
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
    scalarList& layerDiag,
    bool& singular,
    label& refCell,
    scalar& refExcess
) const
{
    const lduMatrix& A = matrix();
    const labelUList& l = A.lduAddr().lowerAddr();
    const labelUList& u = A.lduAddr().upperAddr();
    const scalarField& upper = A.upper();
    const scalarField& diag = A.diag();
    const labelList& patchDir = fft.patchDirections();

    // Off-diagonal coefficient of each connection, by direction (positive
    // for laplacian(psi), negative for Sp - laplacian)
    scalarField rowSum(diag);
    vector cMax(vector::uniform(-GREAT)), cMin(vector::uniform(GREAT));

    const List<labelList>& facesByDir = fft.facesByDirection();
    for (direction d = 0; d < 3; ++d)
    {
        scalar hi = -GREAT, lo = GREAT;
        for (const label facei : facesByDir[d])
        {
            hi = max(hi, upper[facei]);
            lo = min(lo, upper[facei]);
        }
        cMax[d] = hi;
        cMin[d] = lo;
    }
    forAll(upper, facei)
    {
        rowSum[l[facei]] += upper[facei];
        rowSum[u[facei]] += upper[facei];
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
        else if
        (
            cMax[d]*cMin[d] <= 0
         || cMax[d] - cMin[d] > stencilTol*max(mag(cMax[d]), mag(cMin[d]))
        )
        {
            bad = "its coefficients in direction " + std::string("xyz", d, 1)
                + " range from " + std::to_string(cMin[d]) + " to "
                + std::to_string(cMax[d]) + " (not one constant)";
        }
    }

    // A pure Laplacian has zero row sums but for at most one reference
    // row (setReference raises the diagonal as it was before the coupled
    // part was added); anything else is a Helmholtz-type operator
    refCell = -1;
    refExcess = 0;
    label nNonZero = 0;
    forAll(rowSum, celli)
    {
        if (mag(rowSum[celli]) > stencilTol*mag(diag[celli]))
        {
            ++nNonZero;
            if (rowSum[celli]*diag[celli] > 0)
            {
                refCell = celli;
                refExcess = rowSum[celli];
            }
        }
    }
    reduce(nNonZero, sumOp<label>());
    label nRef = refCell >= 0 ? 1 : 0;
    reduce(nRef, sumOp<label>());
    singular = nNonZero <= 1 && nRef == nNonZero;
    if (!singular)
    {
        refCell = -1;
        refExcess = 0;
    }

    // The diagonal must be uniform over each y-layer (the reference row
    // aside): the FFTs in x and z then diagonalise the operator
    const labelList& layer = fft.cellLayers();
    scalarList dMin(fft.nLayers(), GREAT), dMax(fft.nLayers(), -GREAT);
    forAll(diag, celli)
    {
        if (celli != refCell)
        {
            const label j = layer[celli];
            dMin[j] = min(dMin[j], diag[celli]);
            dMax[j] = max(dMax[j], diag[celli]);
        }
    }
    Pstream::listCombineGather(dMin, minEqOp<scalar>());
    Pstream::listCombineScatter(dMin);
    Pstream::listCombineGather(dMax, maxEqOp<scalar>());
    Pstream::listCombineScatter(dMax);
    layerDiag = dMax;
    forAll(dMin, j)
    {
        if (dMax[j] - dMin[j] > stencilTol*mag(dMax[j]) && bad.empty())
        {
            bad = "its diagonal varies within the y-layer " + std::to_string(j)
                + " (from " + std::to_string(dMin[j]) + " to "
                + std::to_string(dMax[j]) + "): a non-uniform source term or"
                  " boundary condition";
        }
    }

    bool ok = bad.empty();
    reduce(ok, andOp<bool>());
    if (!ok)
    {
        FatalErrorInFunction
            << "The matrix of " << fieldName_ << " is not a constant-"
            << "coefficient Laplacian or Helmholtz matrix the FFT solver"
            << " inverts: "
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

    scalarList layerDiag;
    bool singular;
    label refCell;
    scalar refExcess;
    const vector coeffs(stencil(fft, layerDiag, singular, refCell, refExcess));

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
    const scalar oldMean = singular ? gAverage(psi) : 0;

    fft.solve(coeffs, layerDiag, singular, b, psi);

    // A singular system's level: the reference value, else the old mean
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
