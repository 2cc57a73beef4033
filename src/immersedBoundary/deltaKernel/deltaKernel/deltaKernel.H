// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::deltaKernel

Description
    Base of the regularized delta functions of the immersed boundary
    method: a one-dimensional kernel phi(r) of the distance r in grid
    spacings, with support |r| < halfWidth(); the three-dimensional delta
    is phi(rx) phi(ry) phi(rz)/h^3.

    weights() gives, for a point at s (in units of cells, measured so that
    cell i has its centre at s = i), the first cell of the support and the
    width() weights of the support's cells.  Interpolation and spreading
    use the same weights, which makes them exact adjoints.  The kernels
    satisfy the discrete moment conditions sum phi(i - s) = 1,
    sum (i - s) phi(i - s) = 0 for every s (and sum phi^2 = const).

Usage
    In constant/immersedBoundaryProperties:
    \verbatim
    kernel      roma3;      // Roma et al. (1999), 3 cells; or peskin4
    \endverbatim
    In code:
    \verbatim
    autoPtr<deltaKernel> k(deltaKernel::New(dict));
    label i0; scalar w[deltaKernel::maxWidth];
    k->weights(s, i0, w);   // cells i0 .. i0 + k->width() - 1
    \endverbatim

SourceFiles
    deltaKernel.C
    deltaKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef deltaKernel_H
#define deltaKernel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class deltaKernel
{
public:

    //- Widest support of any kernel [cells]
    static const label maxWidth = 4;

    //- Runtime type information
    TypeName("deltaKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        deltaKernel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        deltaKernel() = default;

        //- Select the kernel named by the keyword 'kernel' of dict
        static autoPtr<deltaKernel> New(const dictionary& dict);


    //- Destructor
    virtual ~deltaKernel() = default;


    // Member Functions

        //- phi(r), r in grid spacings
        virtual scalar phi(const scalar r) const = 0;

        //- Support half-width [grid spacings]
        virtual scalar halfWidth() const = 0;

        //- Cells in the support: 2 halfWidth
        label width() const
        {
            return label(2*halfWidth() + 0.5);
        }

        //- The first cell i0 of the support of a point at s and the
        //  weights phi(i0 + a - s) of the width() cells
        void weights(const scalar s, label& i0, scalar w[]) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
