// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::linkedCells

Description
    Linked-cell binning of points for O(N) neighbour search: a uniform
    lattice of cells no smaller than a given size over a box; each cell
    holds a linked list of the points in it.

    In a wrapped (periodic) direction the lattice covers the box exactly and
    neighbour cells wrap around; callers then use minimum-image distances.
    In any other direction one halo cell on each side collects points
    outside the box (ghost copies), and points further out are clamped
    into the halo.

    Every pair of points closer than the cell size lies in the same or in
    adjacent cells, so candidates() of a point lists all its neighbours
    within that distance (and some further away).

    Two ways to fill it: insert() (or bin()) builds the linked lists, for
    points added one by one; sort() puts whole lists of points in cell
    order (a counting sort), so that each cell's points are contiguous:
    sorted(cellBegin(c)) .. sorted(cellEnd(c) - 1), in the order given.

Usage
    \verbatim
    linkedCells cells(lo, hi, cutoff, wrap);   // wrap: FixedList<bool, 3>
    cells.bin(positions);                      // or clear() and insert()
    DynamicList<label> near;
    cells.candidates(p, near);
    for (const label c : cells.neighbours(cells.cellIndex(p)))
    {
        for (label j = cells.first(c); j >= 0; j = cells.next(j)) { ... }
    }

    cells.sort(owned, ghosts);                 // ghosts as owned.size() + k
                                               // (after the owned in a cell)
    for (const label c : cells.neighbours(cells.cellIndex(p)))
    {
        for (label k = cells.cellBegin(c); k < cells.cellEnd(c); ++k)
        {
            const label j = cells.sorted(k); ...
        }
    }
    \endverbatim

SourceFiles
    linkedCells.C
    linkedCellsI.H

\*---------------------------------------------------------------------------*/

#ifndef linkedCells_H
#define linkedCells_H

#include "point.H"
#include "labelVector.H"
#include "labelList.H"
#include "DynamicList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class linkedCells
{
    // Private data

        //- Lower corner of the box
        point lo_;

        //- Cell size per direction
        vector size_;

        //- Cells per direction inside the box
        labelVector n_;

        //- Wrapped (periodic) directions
        FixedList<bool, 3> wrap_;

        //- Cells per direction including the halo
        labelVector nTotal_;

        //- First point of each cell (-1: empty)
        labelList head_;

        //- Next point in the same cell (-1: last)
        DynamicList<label> next_;

        //- Each cell's neighbour cells (itself included, each once)
        labelListList neighbours_;

        //- sort(): where each cell's points start in sorted_
        labelList cellStart_;

        //- sort(): where each cell's points of the second list start
        labelList secondStart_;

        //- sort(): the points in cell order
        DynamicList<label> sorted_;

        //- sort(): cell of each point
        DynamicList<label> cellOfPoint_;

        //- sort(): fill positions
        labelList fill_;


    // Private Member Functions

        //- Linear index of a cell of the whole lattice
        inline label index(const labelVector& c) const;

        //- The neighbour cells of cell c
        labelList findNeighbours(const labelVector& c) const;


public:

    // Constructors

        //- Construct over the box [lo, hi] with cells of at least minSize
        linkedCells
        (
            const point& lo,
            const point& hi,
            const scalar minSize,
            const FixedList<bool, 3>& wrap
        );


    // Member Functions

        //- Lattice cell of a point (halo or clamped outside the box)
        inline labelVector cellOf(const point& p) const;

        //- Cell size per direction
        inline const vector& size() const;

        //- Remove all points
        void clear();

        //- Add point i at p; points must be inserted as 0, 1, 2, ...
        void insert(const label i, const point& p);

        //- Replace the contents with the given points
        void bin(const UList<point>& points);

        //- Append to near the points in p's cell and its neighbours
        void candidates(const point& p, DynamicList<label>& near) const;

        //- Put the points of a, then those of b (numbered a.size() + k),
        //  in cell order; keeps the given order within a cell
        void sort(const UList<point>& a, const UList<point>& b);

        //- sort(): first position of cell c's points
        inline label cellBegin(const label c) const;

        //- sort(): one past the last position of cell c's points
        inline label cellEnd(const label c) const;

        //- sort(): first position of cell c's points of the second list
        inline label cellSecondBegin(const label c) const;

        //- sort(): the point at position k
        inline label sorted(const label k) const;

        //- sort(): cell index of point i
        inline label cellOfPoint(const label i) const;

        //- Number of cells, halo included
        inline label nCells() const;

        //- Index of the cell of p
        inline label cellIndex(const point& p) const;

        //- Neighbour cells of cell c, itself included
        inline const labelList& neighbours(const label c) const;

        //- First point in cell c (-1: none)
        inline label first(const label c) const;

        //- Point after i in its cell (-1: none)
        inline label next(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "linkedCellsI.H"

#endif

// ************************************************************************* //
