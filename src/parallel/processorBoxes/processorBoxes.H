// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::processorBoxes

Description
    The boxes of cells of every processor of a cartesianGrid's
    decomposition, in global (i,j,k), with the processor across each face
    of this one's box and the test whether a range of cells, or one of its
    periodic images, meets a processor's box.

    Construction gathers every processor's box (collective).  It is a
    MeshObject: the users (FFT solver, DEM cloud, immersed boundaries, the
    neighbour exchange) share one instance through processorBoxes::New(mesh).

Usage
    Nothing to configure: the decomposition is the input (method simple or
    hierarchical in system/decomposeParDict).  In code
    \verbatim
    const processorBoxes& boxes = processorBoxes::New(mesh);
    const cartesianGrid::box& b = boxes[proci];
    const label above = boxes.neighbour(vector::Y, 1);   // noNeighbour: wall
    if (boxes.meets(lo, hi, proci)) { ... }            // lo, hi: cells
    \endverbatim

SourceFiles
    processorBoxes.C

\*---------------------------------------------------------------------------*/

#ifndef processorBoxes_H
#define processorBoxes_H

#include "cartesianGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class processorBoxes
:
    public MeshObject<fvMesh, TopologicalMeshObject, processorBoxes>
{
public:

    //- Marks a missing neighbour (a wall or an empty direction)
    static const label noNeighbour = -1;

    //- Marks a face not shared with exactly one box of the same extent
    //  (several processors, or one whose box is not aligned with this one)
    static const label severalNeighbours = -2;


private:

    // Private data

        const cartesianGrid& grid_;

        //- Every processor's box (one entry in serial)
        List<cartesianGrid::box> boxes_;

        //- Neighbour processor below (0) and above (1) in each direction
        FixedList<FixedList<label, 2>, 3> neighbours_;


    // Private Member Functions

        //- Find the neighbour processor in each direction
        void findNeighbours();


public:

    //- Runtime type information
    TypeName("processorBoxes");


    // Constructors

        //- Gather the boxes of the mesh's cartesianGrid (collective)
        explicit processorBoxes(const fvMesh& mesh);


    //- Destructor
    virtual ~processorBoxes() = default;


    // Member Functions

        //- Every processor's box
        const List<cartesianGrid::box>& boxes() const
        {
            return boxes_;
        }

        label size() const
        {
            return boxes_.size();
        }

        const cartesianGrid::box& operator[](const label proci) const
        {
            return boxes_[proci];
        }

        //- Neighbour processor in direction d: side 0 below, 1 above.
        //  The processor itself when it closes a periodic direction
        //  alone; noNeighbour at walls and in empty directions.
        label neighbour(const direction d, const label side) const
        {
            return neighbours_[d][side];
        }

        //- Does the range of cells lo to hi (inclusive; in periodic
        //  directions it may reach beyond the domain and wraps) meet the
        //  box of processor proci?
        bool meets
        (
            const labelVector& lo,
            const labelVector& hi,
            const label proci
        ) const;

        //- Print the neighbours: a line that continues the grid's
        //  summary (cartesianGrid::writeInfo)
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
