// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::deltaKernels::peskin4

Description
    The four-point kernel of Peskin (2002), r = |x|/h:
      phi = (3 - 2 r + sqrt(1 + 4 r - 4 r^2))/8   for r <= 1,
      phi = (5 - 2 r - sqrt(-7 + 12 r - 4 r^2))/8 for 1 < r <= 2,
    zero beyond: the support is four cells wide (sum phi^2 = 3/8).

Usage
    In constant/immersedBoundaryProperties:
    \verbatim
    kernel      peskin4;
    \endverbatim

SourceFiles
    peskin4.C

\*---------------------------------------------------------------------------*/

#ifndef peskin4_H
#define peskin4_H

#include "deltaKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace deltaKernels
{

class peskin4
:
    public deltaKernel
{
public:

    //- Runtime type information
    TypeName("peskin4");


    // Constructors

        explicit peskin4(const dictionary& dict)
        {}


    //- Destructor
    virtual ~peskin4() = default;


    // Member Functions

        virtual scalar phi(const scalar r) const;

        virtual scalar halfWidth() const
        {
            return 2;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace deltaKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
