// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::cartesianGrid

Description
    The uniform Cartesian structure of an fvMesh: global origin, spacing and
    cell counts, periodic (cyclic) and empty (2D) directions, this
    processor's box of cells in global (i,j,k), and O(1) maps between global
    (i,j,k) and local cell labels.  The boxes of all processors and their
    neighbours are the parallel layer's (processorBoxes, src/parallel).

    Construction verifies that the mesh (serial, or one processor's part
    after decomposePar) is a uniform grid of axis-aligned hexahedra and that
    each processor's cells form a box; anything else stops with a FatalError
    that says what is wrong and what to do.

    It is a MeshObject: every user (solver, IBM, DEM, FFT solver, bed
    analysis) shares one instance through cartesianGrid::New(mesh).

Usage
    Nothing to configure; the mesh is the input.  A blockMeshDict it accepts:
    \verbatim
    blocks ( hex (0 1 2 3 4 5 6 7) (128 64 64) simpleGrading (1 1 1) );
    \endverbatim
    and in system/decomposeParDict
    \verbatim
    method          simple;     // or hierarchical
    coeffs { n (2 1 1); }
    \endverbatim
    In code
    \verbatim
    const cartesianGrid& grid = cartesianGrid::New(mesh);
    const label celli = grid.cellLabel(labelVector(i, j, k));  // -1: not here
    const labelVector ijk = grid.ijk(celli);
    \endverbatim

SourceFiles
    cartesianGrid.C

\*---------------------------------------------------------------------------*/

#ifndef cartesianGrid_H
#define cartesianGrid_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "labelVector.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cartesianGrid
:
    public MeshObject<fvMesh, TopologicalMeshObject, cartesianGrid>
{
public:

    //- A box of cells in global (i,j,k): first index and count per direction
    struct box
    {
        labelVector start;
        labelVector size;
    };


private:

    // Private data

        //- Lower corner of the global domain
        point origin_;

        //- Cell size per direction
        vector spacing_;

        //- Global cell counts
        labelVector nCells_;

        //- Directions closed by cyclic patches
        FixedList<bool, 3> periodic_;

        //- Directions with empty patches (one cell thick, 2D case)
        FixedList<bool, 3> empty_;

        //- This processor's box
        box localBox_;

        //- Local cell label at each local linear index (i fastest)
        labelList cellAt_;

        //- Local linear index of each local cell
        labelList indexOf_;


    // Private Member Functions

        //- Find spacing, origin and counts; check uniformity
        void findLattice(const fvMesh& mesh);

        //- Find periodic and empty directions from the patches
        void findPeriodicity(const fvMesh& mesh);

        //- Index the cells and check that they form a box
        void indexCells(const fvMesh& mesh);

        //- Stop on all processors if any one failed a check
        static void check(bool ok, const std::string& what);


public:

    //- Runtime type information
    TypeName("cartesianGrid");


    // Constructors

        //- Construct from the mesh, verifying its structure
        explicit cartesianGrid(const fvMesh& mesh);


    //- Destructor
    virtual ~cartesianGrid() = default;


    // Member Functions

        // Global lattice

            inline const point& origin() const;
            inline const vector& spacing() const;
            inline const labelVector& nCells() const;
            inline bool periodic(direction d) const;
            inline bool empty(direction d) const;

            //- Centre of global cell (i,j,k)
            inline point cellCentre(const labelVector& ijk) const;

            //- (i,j,k) mapped into the domain across periodic directions
            inline labelVector wrap(const labelVector& ijk) const;


        // This processor

            inline const box& localBox() const;

            //- Is global (i,j,k) one of this processor's cells?
            inline bool isLocal(const labelVector& ijk) const;

            //- Local cell label of global (i,j,k); -1 if not local
            inline label cellLabel(const labelVector& ijk) const;

            //- Global (i,j,k) of a local cell
            inline labelVector ijk(label celli) const;


        //- Print a summary
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "cartesianGridI.H"

#endif

// ************************************************************************* //
