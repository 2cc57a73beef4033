// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::neighbourExchange

Description
    The processors near each other on the boxes of a cartesianGrid's
    decomposition, and the exchange of messages between them alone.

    Two processors are neighbours when their boxes, or a periodic image of
    one, come closer than the reach in every direction (a box test, so that
    both the spheres' distance tests of the DEM and the cell ranges of the
    immersed boundaries' kernels lie inside it).  The reach grows on
    request (require) and never shrinks; every processor computes the same
    symmetric set from the same global boxes, so a request costs no
    message if all ask for the same reach.

    The DEM cloud owns one (its particles' migration, the choice of its
    ghosts and the ghosts' pruning) and the immersed boundaries use the
    cloud's (the spheres whose kernels reach other processors): one
    geometry and one exchange for both.  A message goes to neighbours only,
    sizes first (one label each way per neighbour), then the data, all
    non-blocking, on a tag of its own: nothing scales with the number of
    processors, unlike an all-to-all of sizes.  Where a sender may not know
    whether its receivers are neighbours (the first migration of particles
    read from anywhere), exchange(..., true) falls back to the all-to-all.

Usage
    \verbatim
    neighbourExchange nbrs(grid, reach);    // reach [m] >= 0
    nbrs.require(largerReach);              // collective: the same value

    // Processors (and periodic shifts) within r of p
    DynamicList<label> procs;
    DynamicList<labelVector> shifts;
    nbrs.targets(p, r, procs, shifts);

    neighbourBuffers buffers(nbrs);         // as PstreamBuffers
    buffers.out(q) << data;                 // q: a neighbour
    buffers.finishedSends();
    if (buffers.received(q)) { buffers.in(q) >> data; }
    \endverbatim

SourceFiles
    neighbourExchange.C
    neighbourExchangeI.H

\*---------------------------------------------------------------------------*/

#ifndef neighbourExchange_H
#define neighbourExchange_H

#include "processorBoxes.H"
#include "DynamicList.H"
#include "boolList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class neighbourExchange
{
    // Private data

        //- Every processor's box of cells
        const processorBoxes& procBoxes_;

        //- Every processor's box
        List<point> boxLo_;
        List<point> boxHi_;

        //- The domain and its periodic directions
        point lo_;
        point hi_;
        FixedList<bool, 3> periodic_;

        scalar reach_;

        //- The other processors within reach, ascending
        labelList neighbours_;
        boolList isNeighbour_;

        //- The message tag of the exchanges
        int tag_;


    // Private Member Functions

        //- Recompute the neighbours for reach_
        void findNeighbours();

public:

    // Constructors

        //- The boxes of grid's decomposition
        neighbourExchange(const cartesianGrid& grid, const scalar reach);


    // Member Functions

        // Geometry

            //- Every processor's box of cells
            inline const processorBoxes& procBoxes() const;

            inline const point& boxLo(const label proci) const;
            inline const point& boxHi(const label proci) const;
            inline scalar reach() const;

            //- Widen the reach to at least r (collective: call it with the
            //  same r on every processor)
            void require(const scalar r);

            //- The other processors within reach of this one's box
            inline const labelList& neighbours() const;
            inline bool isNeighbour(const label proci) const;

            //- p shifted by s (-1, 0, 1 per periodic direction) periods
            point image(const point& p, const labelVector& s) const;

            //- The processors, this one and its neighbours, whose boxes
            //  lie closer than r <= reach() to p or its periodic images
            //  (shift s), except p itself here; shifts outermost (z, y, x
            //  from -1), processors ascending within
            void targets
            (
                const point& p,
                const scalar r,
                DynamicList<label>& procs,
                DynamicList<labelVector>& shifts
            ) const;


        // Exchange

            //- Send each non-empty send[q] to q and receive into recv[q]
            //  what q sent here.  Neighbours only (a FatalError otherwise)
            //  unless anyProcessor: then any processor, through an
            //  all-to-all of sizes if one sender needs it (collective)
            void exchange
            (
                const UList<List<char>>& send,
                List<List<char>>& recv,
                const bool anyProcessor = false
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "neighbourExchangeI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
