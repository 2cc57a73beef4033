// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::deltaKernels::roma3

Description
    The three-point kernel of Roma, Peskin & Berger (1999), r = |x|/h:
      phi = (1 + sqrt(1 - 3 r^2))/3              for r <= 1/2,
      phi = (5 - 3 r - sqrt(1 - 3 (1 - r)^2))/6  for 1/2 < r <= 3/2,
    zero beyond: the support is three cells wide (sum phi^2 = 1/2).

Usage
    In constant/immersedBoundaryProperties:
    \verbatim
    kernel      roma3;
    \endverbatim

SourceFiles
    roma3.C

\*---------------------------------------------------------------------------*/

#ifndef roma3_H
#define roma3_H

#include "deltaKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace deltaKernels
{

class roma3
:
    public deltaKernel
{
public:

    //- Runtime type information
    TypeName("roma3");


    // Constructors

        explicit roma3(const dictionary& dict)
        {}


    //- Destructor
    virtual ~roma3() = default;


    // Member Functions

        virtual scalar phi(const scalar r) const;

        virtual scalar halfWidth() const
        {
            return 1.5;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace deltaKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
