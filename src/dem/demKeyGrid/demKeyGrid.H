// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demKeyGrid

Description
    The key grid of a demCloud and the spatial sort of its particles.

    The key grid covers the domain with cells no smaller than the cutoff
    (demNeighbourLists: largest diameter + Delta_c + skin), the same on
    every processor.  sort() gives each owned particle its key (its cell,
    then its id, then the periodic image: every sum over partners then
    has the same order in serial and in parallel) and stores the particles
    by cell, x fastest, then by id: the particles of a row of three cells
    are one range of indices (cellStart()), which the neighbour search
    scans.

Usage
    \verbatim
    demKeyGrid keys(lo, hi);
    keys.setup(cutoff, exchange.boxLo(me), exchange.boxHi(me));
    keys.sort(particles, kept);     // keys, storage order (a rebuild)
    keys.localCell(x);              // in [0, keys.nLocal())
    keys.cellStart()[cell];         // the first particle of a local cell
    \endverbatim

SourceFiles
    demKeyGrid.C
    demKeyGridI.H

\*---------------------------------------------------------------------------*/

#ifndef demKeyGrid_H
#define demKeyGrid_H

#include "demParticles.H"
#include "labelVector.H"
#include "point.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demKeyGrid
{
public:

    typedef dem::sortKey sortKey;


private:

    // Private data

        //- The domain
        const point lo_;
        const point hi_;

        //- The global grid of the sort keys: cells per direction and their
        //  size; the range of its cells over this processor's box
        labelVector keyCells_;
        vector keyCellSize_;
        labelVector keyLo_;
        labelVector keyHi_;

        //- Where each local cell's particles start (sort; the search reads
        //  it)
        labelList keyCellStart_;

        //- Scratch of the sort (kept: no allocation)
        DynamicList<label> cell_;
        labelList order_;


public:

    // Constructors

        //- Construct for the domain [lo, hi]
        demKeyGrid(const point& lo, const point& hi);

        //- No copy construct
        demKeyGrid(const demKeyGrid&) = delete;

        //- No copy assignment
        void operator=(const demKeyGrid&) = delete;


    // Member Functions

        //- The cells no smaller than cutoff, and the range of them over
        //  this processor's box [boxLo, boxHi]
        void setup(const scalar cutoff, const point& boxLo, const point& boxHi);

        //- The cell of the global key grid holding a point
        inline labelVector keyCell(const point& p) const;

        //- The local cells per direction
        inline labelVector nLocal() const;

        //- The local cell holding a point, clamped into the local range
        inline labelVector localCell(const point& p) const;

        //- Where each local cell's particles start in storage (x fastest;
        //  one more entry: the end)
        inline const labelList& cellStart() const;

        //- Set the keys; order the owned particles by key (by cell of the
        //  key grid, then by id), keeping only those in kept
        void sort(demParticles& particles, const labelUList& kept);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demKeyGridI.H"

#endif

// ************************************************************************* //
