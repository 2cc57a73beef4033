// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    cartesianGrid: verification and indexing of a uniform Cartesian fvMesh
\*---------------------------------------------------------------------------*/

#include "cartesianGrid.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "emptyPolyPatch.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(cartesianGrid, 0);
}

namespace
{
    // Relative tolerance of all geometric comparisons, in cell widths
    const Foam::scalar relTol = 1e-6;

    const char* const axisName[3] = {"x", "y", "z"};

    // The axis a unit normal is aligned with, or -1
    Foam::label alignedAxis(const Foam::vector& n)
    {
        for (Foam::direction d = 0; d < 3; ++d)
        {
            if (Foam::mag(n[d]) > 1 - relTol)
            {
                return d;
            }
        }
        return -1;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cartesianGrid::check(const bool ok, const std::string& what)
{
    // Every processor takes part, so that a failure on one stops all
    // together with the reason, instead of leaving the others waiting
    List<string> reasons(Pstream::nProcs());
    reasons[Pstream::myProcNo()] = ok ? string() : string(what);
    Pstream::gatherList(reasons);
    Pstream::scatterList(reasons);

    forAll(reasons, proci)
    {
        if (!reasons[proci].empty())
        {
            const std::string where
            (
                Pstream::parRun()
              ? " (processor " + std::to_string(proci) + ")" : ""
            );
            FatalErrorInFunction
                << "The mesh is not one the cartesianGrid layer can handle"
                << where.c_str() << ":" << nl
                << "    " << reasons[proci].c_str() << nl
                << exit(FatalError);
        }
    }
}


void Foam::cartesianGrid::findLattice(const fvMesh& mesh)
{
    const pointField& points = mesh.points();
    const cellList& cells = mesh.cells();
    const faceList& faces = mesh.faces();

    vector minSize(vector::uniform(GREAT));
    vector maxSize(vector::uniform(-GREAT));
    std::string bad;

    forAll(cells, celli)
    {
        const cell& c = cells[celli];
        const boundBox bb(points, c.labels(faces), false);
        const vector size(bb.span());

        bool hex = c.size() == 6;
        for (const label facei : c)
        {
            hex = hex && faces[facei].size() == 4
             && alignedAxis(mesh.faceAreas()[facei]/mag(mesh.faceAreas()[facei])) >= 0;
        }
        hex = hex
         && mag(mesh.cellVolumes()[celli] - cmptProduct(size)) < relTol*cmptProduct(size);

        if (!hex && bad.empty())
        {
            bad = "cell " + std::to_string(celli) + " at "
                + Foam::name(mesh.cellCentres()[celli])
                + " is not an axis-aligned hexahedron. Build the mesh with"
                  " blockMesh from axis-aligned blocks.";
        }
        minSize = min(minSize, size);
        maxSize = max(maxSize, size);
    }
    check(bad.empty(), bad);

    reduce(minSize, minOp<vector>());
    reduce(maxSize, maxOp<vector>());

    for (direction d = 0; d < 3; ++d)
    {
        check
        (
            maxSize[d] - minSize[d] <= relTol*maxSize[d],
            std::string("the cell width in ") + axisName[d]
          + " is not uniform: it ranges from " + Foam::name(minSize[d])
          + " to " + Foam::name(maxSize[d])
          + ". Use a uniform grid (simpleGrading (1 1 1) in blockMeshDict)."
        );
    }
    spacing_ = 0.5*(minSize + maxSize);

    boundBox domain(points, false);
    domain.reduce();
    origin_ = domain.min();

    for (direction d = 0; d < 3; ++d)
    {
        const scalar n = domain.span()[d]/spacing_[d];
        nCells_[d] = label(n + 0.5);
        check
        (
            mag(n - nCells_[d]) < 1e-3,
            std::string("the domain length in ") + axisName[d]
          + " is not a whole number of cells"
        );
    }
}


void Foam::cartesianGrid::findPeriodicity(const fvMesh& mesh)
{
    periodic_ = false;
    empty_ = false;

    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (pp.empty())
        {
            continue;
        }
        const vector& n = pp.faceAreas()[0];
        const label d = alignedAxis(n/mag(n));

        if (isA<cyclicPolyPatch>(pp) || isA<processorCyclicPolyPatch>(pp))
        {
            periodic_[d] = true;
        }
        else if (isA<emptyPolyPatch>(pp))
        {
            empty_[d] = true;
        }
    }

    for (direction d = 0; d < 3; ++d)
    {
        bool p = periodic_[d], e = empty_[d];
        reduce(p, orOp<bool>());
        reduce(e, orOp<bool>());
        periodic_[d] = p;
        empty_[d] = e;

        check
        (
            !e || nCells_[d] == 1,
            std::string("the empty direction ") + axisName[d]
          + " has " + std::to_string(nCells_[d])
          + " cells; a 2D mesh has exactly one cell across its empty patches"
        );
    }
}


void Foam::cartesianGrid::indexCells(const fvMesh& mesh)
{
    const vectorField& C = mesh.cellCentres();

    List<labelVector> cellIjk(C.size());
    labelVector lo(labelVector::uniform(labelMax));
    labelVector hi(labelVector::uniform(labelMin));
    std::string bad;

    forAll(C, celli)
    {
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = (C[celli][d] - origin_[d])/spacing_[d] - 0.5;
            cellIjk[celli][d] = label(std::round(s));
            if (mag(s - cellIjk[celli][d]) > 1e-3 && bad.empty())
            {
                bad = "cell " + std::to_string(celli)
                    + " is off the uniform lattice of the domain";
            }
        }
        lo = min(lo, cellIjk[celli]);
        hi = max(hi, cellIjk[celli]);
    }
    check(bad.empty(), bad);

    box local;
    local.start = C.empty() ? labelVector::zero : lo;
    local.size = C.empty() ? labelVector::zero : hi - lo + labelVector::one;

    check
    (
        cmptProduct(local.size) == C.size(),
        "its " + std::to_string(C.size()) + " cells do not fill their"
        " bounding box of " + std::to_string(cmptProduct(local.size))
      + " cells: the decomposition is not a box decomposition. Use method"
        " simple or hierarchical in system/decomposeParDict, with processor"
        " counts n that divide the cell count of each direction (scotch and"
        " metis give irregular pieces)."
    );

    cellAt_.setSize(C.size(), -1);
    indexOf_.setSize(C.size());
    forAll(C, celli)
    {
        const labelVector r(cellIjk[celli] - local.start);
        const label n = r.x() + local.size.x()*(r.y() + local.size.y()*r.z());
        indexOf_[celli] = n;
        cellAt_[n] = celli;
    }

    localBox_ = local;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cartesianGrid::cartesianGrid(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, cartesianGrid>(mesh)
{
    findLattice(mesh);
    findPeriodicity(mesh);
    indexCells(mesh);

    if (debug)
    {
        writeInfo(Info);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cartesianGrid::writeInfo(Ostream& os) const
{
    const box& b = localBox();
    os  << "cartesianGrid:" << nl
        << "    origin    " << origin_ << nl
        << "    spacing   " << spacing_ << nl
        << "    nCells    " << nCells_ << nl
        << "    periodic  " << periodic_ << nl
        << "    empty     " << empty_ << nl
        << "    box       start " << b.start << " size " << b.size << endl;
}


// ************************************************************************* //
