// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demDomain

Description
    The domain of a demCloud: the box of the cartesianGrid layer, its
    periodic directions and its walls (the bounds of the non-periodic
    directions).  wrap() brings centres that left the box in a periodic
    direction back by one period; the cloud wraps only at a rebuild, so
    that the periodic images of the ghosts stay consistent in between.

Usage
    \verbatim
    const demDomain domain(grid);
    domain.lo(); domain.hi();           // the box [lo, hi]
    domain.periodic()[d];               // is direction d periodic?
    domain.wallDirs();                  // the non-periodic directions
    domain.wrap(particles.x());         // at a rebuild
    \endverbatim

SourceFiles
    demDomain.C

\*---------------------------------------------------------------------------*/

#ifndef demDomain_H
#define demDomain_H

#include "cartesianGrid.H"
#include "FixedList.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demDomain
{
    // Private data

        const point lo_;
        const point hi_;
        const FixedList<bool, 3> periodic_;

        //- The non-periodic directions (walls at lo and hi)
        const labelList wallDirs_;


    // Private Member Functions

        static FixedList<bool, 3> periodicDirs(const cartesianGrid& grid);
        static labelList walls(const cartesianGrid& grid);


public:

    // Constructors

        //- Construct from the grid's box and periodic directions
        explicit demDomain(const cartesianGrid& grid);


    // Member Functions

        const point& lo() const
        {
            return lo_;
        }

        const point& hi() const
        {
            return hi_;
        }

        const FixedList<bool, 3>& periodic() const
        {
            return periodic_;
        }

        const labelList& wallDirs() const
        {
            return wallDirs_;
        }

        //- Move the centres beyond the box in a periodic direction back by
        //  one period
        void wrap(vectorField& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
