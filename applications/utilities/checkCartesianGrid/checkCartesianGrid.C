// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    checkCartesianGrid

Description
    Verify that the mesh (serial or decomposed) is a uniform Cartesian grid
    the cartesianGrid layer accepts, print its structure per processor, and
    check the (i,j,k) <-> cell label maps against the cell centres.

Usage
    \verbatim
    checkCartesianGrid
    mpirun -np 2 checkCartesianGrid -parallel
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "processorBoxes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noFunctionObjects();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const cartesianGrid& grid = cartesianGrid::New(mesh);
    const processorBoxes& boxes = processorBoxes::New(mesh);

    grid.writeInfo(Info);
    boxes.writeInfo(Info);

    const cartesianGrid::box& b = grid.localBox();
    Pout<< "box start " << b.start << " size " << b.size
        << " neighbours";
    for (direction d = 0; d < 3; ++d)
    {
        Pout<< ' ' << boxes.neighbour(d, 0) << ' ' << boxes.neighbour(d, 1);
    }
    Pout<< endl;

    // Round trip of every local cell, and the centre it maps to
    label nBad = 0;
    scalar maxCentreError = 0;
    forAll(mesh.C(), celli)
    {
        const labelVector ijk = grid.ijk(celli);
        nBad += grid.cellLabel(ijk) != celli;
        maxCentreError = max
        (
            maxCentreError,
            mag(grid.cellCentre(ijk) - mesh.C()[celli])/mag(grid.spacing())
        );
    }
    // Out-of-box indices are not local
    nBad += grid.cellLabel(b.start - labelVector::one) != -1;
    nBad += grid.cellLabel(b.start + b.size) != -1;

    reduce(nBad, sumOp<label>());
    reduce(maxCentreError, maxOp<scalar>());

    Info<< "ijk round trip mismatches " << nBad << nl
        << "max centre error " << maxCentreError << nl;

    if (nBad || maxCentreError > 1e-8)
    {
        FatalErrorInFunction
            << "cartesianGrid maps are inconsistent" << exit(FatalError);
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
