// SPDX-License-Identifier: GPL-3.0-or-later
#include "processorBoxes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(processorBoxes, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::processorBoxes::findNeighbours()
{
    const cartesianGrid::box& me = grid_.localBox();
    const labelVector& nCells = grid_.nCells();

    for (direction d = 0; d < 3; ++d)
    {
        for (label side = 0; side < 2; ++side)
        {
            label layer = side ? me.start[d] + me.size[d] : me.start[d] - 1;
            label& nbr = neighbours_[d][side];
            nbr = noNeighbour;

            if
            (
                grid_.empty(d)
             || ((layer < 0 || layer >= nCells[d]) && !grid_.periodic(d))
            )
            {
                continue;
            }
            layer = (layer + nCells[d]) % nCells[d];

            // Boxes that touch this face of my box
            forAll(boxes_, proci)
            {
                const cartesianGrid::box& b = boxes_[proci];
                bool touches =
                    b.start[d] <= layer && layer < b.start[d] + b.size[d];
                bool aligned = true;
                for (direction e = 0; e < 3; ++e)
                {
                    if (e == d) continue;
                    touches = touches
                     && b.start[e] < me.start[e] + me.size[e]
                     && me.start[e] < b.start[e] + b.size[e];
                    aligned = aligned
                     && b.start[e] == me.start[e] && b.size[e] == me.size[e];
                }
                if (touches)
                {
                    nbr = (nbr == noNeighbour && aligned)
                        ? proci : severalNeighbours;
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorBoxes::processorBoxes(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, processorBoxes>(mesh),
    grid_(cartesianGrid::New(mesh))
{
    List<labelVector> starts(Pstream::nProcs()), sizes(Pstream::nProcs());
    starts[Pstream::myProcNo()] = grid_.localBox().start;
    sizes[Pstream::myProcNo()] = grid_.localBox().size;
    Pstream::gatherList(starts);
    Pstream::scatterList(starts);
    Pstream::gatherList(sizes);
    Pstream::scatterList(sizes);

    boxes_.setSize(Pstream::nProcs());
    forAll(boxes_, proci)
    {
        boxes_[proci].start = starts[proci];
        boxes_[proci].size = sizes[proci];
    }
    findNeighbours();

    if (debug)
    {
        writeInfo(Info);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::processorBoxes::meets
(
    const labelVector& lo,
    const labelVector& hi,
    const label proci
) const
{
    const cartesianGrid::box& bx = boxes_[proci];
    for (direction d = 0; d < 3; ++d)
    {
        const label n = grid_.nCells()[d];
        const label a = bx.start[d], b = bx.start[d] + bx.size[d] - 1;
        bool any = false;
        if (grid_.periodic(d))
        {
            if (hi[d] - lo[d] + 1 >= n)
            {
                continue;
            }
            for (label shift = -n; shift <= n; shift += n)
            {
                any = any || (lo[d] + shift <= b && hi[d] + shift >= a);
            }
        }
        else
        {
            any = lo[d] <= b && hi[d] >= a;
        }
        if (!any)
        {
            return false;
        }
    }
    return true;
}


void Foam::processorBoxes::writeInfo(Ostream& os) const
{
    os  << "    neighbours " << neighbours_ << endl;
}


// ************************************************************************* //
