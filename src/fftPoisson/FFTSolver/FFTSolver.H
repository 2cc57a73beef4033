// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::FFTSolver

Description
    Direct lduMatrix solver for constant-coefficient Poisson and Helmholtz
    equations on a uniform Cartesian grid periodic in x and z: the
    projection's laplacian(psi) with zeroGradient or periodic y boundaries,
    and the Crank-Nicolson momentum matrix Sp(1/dt) - laplacian(nu, U) with
    walls or slip.  One pass of poissonFFT, exact to round-off, in serial and
    in parallel.

    Each solve first checks that the matrix is such a stencil: one positive
    coefficient per direction on every internal and coupled face, and a
    diagonal that is uniform over each y-layer (wall rows and Sp terms
    differ between layers, not within one), but for at most one reference
    cell of a pure Laplacian (setReference raises its diagonal).  Anything
    else stops with a FatalError; use GAMG or PCG there.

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
        U
        {
            solver      FFT;    // the Crank-Nicolson step, direct as well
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

        //- The coefficient per direction, the diagonal of each y-layer,
        //  whether it is a pure (singular) Laplacian, its reference cell
        //  (-1: none here) and that cell's diagonal excess; stops unless
        //  the matrix is such a stencil
        vector stencil
        (
            const poissonFFT& fft,
            scalarList& layerDiag,
            bool& singular,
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
