/*---------------------------------------------------------------------------*\
Class
    Foam::FFTSolver

Description
    Direct lduMatrix solver for the constant-coefficient Poisson equation
    that fvm::laplacian assembles on a uniform Cartesian grid periodic in x
    and z, with Neumann (zeroGradient) or periodic boundaries in y: one pass
    of poissonFFT, exact to round-off, in serial and in parallel.

    Each solve first checks that the matrix is that stencil: one positive
    coefficient per direction on every internal and coupled face, rows that
    sum to zero, and at most one reference cell (setReference raises its
    diagonal).  Anything else stops with a FatalError; use GAMG or PCG there.

Usage
    system/controlDict:
    \verbatim
    libs ("libfftPoisson.so");
    \endverbatim
    system/fvSolution:
    \verbatim
    solvers
    {
        p
        {
            solver      FFT;
            tolerance   1e-10;  // only reported against: the solve is direct
            relTol      0;
        }
    }
    \endverbatim

SourceFiles
    FFTSolver.C

\*---------------------------------------------------------------------------*/

#ifndef FFTSolver_H
#define FFTSolver_H

#include "lduMatrix.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class poissonFFT;

class FFTSolver
:
    public lduMatrix::solver
{
    // Private Member Functions

        //- The coefficient per direction, the reference cell (-1: none
        //  here) and its diagonal excess; stops unless the matrix is the
        //  uniform stencil
        vector stencil
        (
            const poissonFFT& fft,
            label& refCell,
            scalar& refExcess
        ) const;


public:

    //- Runtime type information
    TypeName("FFT");


    // Constructors

        FFTSolver
        (
            const word& fieldName,
            const lduMatrix& matrix,
            const FieldField<Field, scalar>& interfaceBouCoeffs,
            const FieldField<Field, scalar>& interfaceIntCoeffs,
            const lduInterfaceFieldPtrsList& interfaces,
            const dictionary& solverControls
        );


    //- Destructor
    virtual ~FFTSolver() = default;


    // Member Functions

        //- Solve the matrix with this solver
        virtual solverPerformance solve
        (
            scalarField& psi,
            const scalarField& source,
            const direction cmpt = 0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
