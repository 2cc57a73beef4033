// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    Construction, indexing, gathering and scattering of cartesianStage
\*---------------------------------------------------------------------------*/

#include "cartesianStage.H"
#include "emptyFvPatch.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(cartesianStage, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cartesianStage::indexCells()
{
    const cartesianGrid::box& b = grid_.localBox();
    stride_[0] = 1;
    stride_[1] = b.size.x() + 2;
    stride_[2] = stride_[1]*(b.size.y() + 2);
    nGhosted_ = stride_[2]*(b.size.z() + 2);

    arrayIndex_.setSize(mesh_.nCells());
    forAll(arrayIndex_, celli)
    {
        const labelVector ijk(grid_.ijk(celli) - b.start);
        arrayIndex_[celli] =
            (ijk.x() + 1) + (ijk.y() + 1)*stride_[1] + (ijk.z() + 1)*stride_[2];
        if
        (
            celli
         && runs_.back().index + runs_.back().size == arrayIndex_[celli]
        )
        {
            ++runs_.back().size;
        }
        else
        {
            runs_.push_back({celli, arrayIndex_[celli], 1});
        }
    }
}


void Foam::cartesianStage::indexFaces()
{
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const vectorField& Sf = mesh_.Sf().primitiveField();
    const labelList& dirs = fft_.faceDirections();

    faceDir_ = dirs;
    faceArray_.setSize(own.size());
    faceSign_.setSize(own.size());
    forAll(own, facei)
    {
        const direction d = dirs[facei];
        const bool ownerAbove = grid_.ijk(own[facei])[d] > grid_.ijk(nei[facei])[d];
        faceArray_[facei] = arrayIndex_[ownerAbove ? own[facei] : nei[facei]];
        faceSign_[facei] = Sf[facei][d] > 0 ? 1 : -1;
    }

    // Boundary patches: walls only across y (poissonFFT checks the rest)
    DynamicList<patchMap> maps;
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& pp = mesh_.boundary()[patchi];
        if (isA<emptyFvPatch>(pp) || pp.size() == 0)
        {
            continue;
        }
        patchMap m;
        m.patchi = patchi;
        m.dir = fft_.patchDirections()[patchi];
        m.side = pp.Sf()[0][m.dir] > 0 ? 1 : 0;
        m.coupled = pp.coupled();
        if (!m.coupled && m.dir != vector::Y)
        {
            FatalErrorInFunction
                << "Patch " << pp.name() << " (type " << pp.type()
                << ") is a boundary normal to direction " << label(m.dir)
                << ". fvSolution RK3 'operators cartesian' needs cyclic"
                << " patches in x and z; walls or free slip only in y."
                << " Use 'operators generic' for this mesh."
                << exit(FatalError);
        }
        const label offset = m.side ? stride_[m.dir] : -stride_[m.dir];
        m.ghost.setSize(pp.size());
        forAll(pp, i)
        {
            m.ghost[i] = arrayIndex_[pp.faceCells()[i]] + offset;
        }
        maps.append(m);
    }
    patches_.transfer(maps);
}


template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::cartesianStage::ghostValues
(
    const fvPatchField<Type>& pf,
    const patchMap& pm
)
{
    // Coupled: the neighbour cells; otherwise the boundary value is the
    // mean of cell and ghost, the patch snGrad their difference
    if (pm.coupled)
    {
        return pf.patchNeighbourField();
    }
    return 2*pf - pf.patchInternalField();
}


void Foam::cartesianStage::gather(const volVectorField& vf)
{
    const vectorField& vi = vf.primitiveField();
    for (const cellRun& r : runs_)
    {
        for (direction m = 0; m < 3; ++m)
        {
            scalar* u = U_[m].data() + r.index;
            const vector* v = vi.cdata() + r.cell;
            for (label i = 0; i < r.size; ++i)
            {
                u[i] = v[i][m];
            }
        }
    }
    gatherGhosts(vf);
}


void Foam::cartesianStage::gatherGhosts(const volVectorField& vf)
{
    for (const patchMap& pm : patches_)
    {
        const vectorField g(ghostValues(vf.boundaryField()[pm.patchi], pm));
        forAll(g, i)
        {
            for (direction m = 0; m < 3; ++m)
            {
                U_[m][pm.ghost[i]] = g[i][m];
            }
        }
    }
}


void Foam::cartesianStage::gather(const volScalarField& sf)
{
    const scalarField& si = sf.primitiveField();
    for (const cellRun& r : runs_)
    {
        const scalar* v = si.cdata() + r.cell;
        std::copy(v, v + r.size, s_.data() + r.index);
    }
    for (const patchMap& pm : patches_)
    {
        const scalarField g(ghostValues(sf.boundaryField()[pm.patchi], pm));
        forAll(g, i)
        {
            s_[pm.ghost[i]] = g[i];
        }
    }
}


void Foam::cartesianStage::gatherFlux(const surfaceScalarField& phi)
{
    const scalarField& pi = phi.primitiveField();
    forAll(pi, facei)
    {
        flux_[faceDir_[facei]][faceArray_[facei]] = faceSign_[facei]*pi[facei];
    }
    for (const patchMap& pm : patches_)
    {
        const scalarField& pb = phi.boundaryField()[pm.patchi];
        const label shift = pm.side ? 0 : stride_[pm.dir];
        const scalar sign = pm.side ? 1 : -1;
        scalarField& f = flux_[pm.dir];
        forAll(pb, i)
        {
            f[pm.ghost[i] + shift] = sign*pb[i];
        }
    }
}


void Foam::cartesianStage::scatterFlux(surfaceScalarField& phi) const
{
    scalarField& pi = phi.primitiveFieldRef();
    forAll(pi, facei)
    {
        pi[facei] = faceSign_[facei]*flux_[faceDir_[facei]][faceArray_[facei]];
    }
    surfaceScalarField::Boundary& bf = phi.boundaryFieldRef();
    for (const patchMap& pm : patches_)
    {
        scalarField& pb = bf[pm.patchi];
        const label shift = pm.side ? 0 : stride_[pm.dir];
        const scalar sign = pm.side ? 1 : -1;
        const scalarField& f = flux_[pm.dir];
        forAll(pb, i)
        {
            pb[i] = sign*f[pm.ghost[i] + shift];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cartesianStage::cartesianStage(const fvMesh& mesh)
:
    mesh_(mesh),
    grid_(cartesianGrid::New(mesh)),
    fft_(poissonFFT::New(mesh)),
    maxDivBefore_(0),
    current_(false),
    convection_(0)
{
    const dictionary& rk3 = mesh.solutionDict().subDict("RK3");
    const word conv(rk3.lookupOrDefault<word>("convection", "fourthOrder"));
    if (conv != "linear" && conv != "cubic" && conv != "fourthOrder")
    {
        FatalIOErrorInFunction(rk3)
            << "RK3 convection " << conv << ": linear, cubic or"
            << " fourthOrder (default)" << exit(FatalIOError);
    }
    convection_ = conv == "cubic" ? 1 : conv == "fourthOrder" ? 2 : 0;

    for (direction d = 0; d < 3; ++d)
    {
        const scalar h = grid_.spacing()[d];
        rh_[d] = grid_.empty(d) ? 0 : 1/h;
        rh2_[d] = sqr(rh_[d]);
    }
    const vector& h = grid_.spacing();
    area_ = vector(h.y()*h.z(), h.z()*h.x(), h.x()*h.y());

    indexCells();
    indexFaces();

    // The wall coefficients need the delta coefficients, whose first use
    // builds the cell centres with an exchange over processor patches:
    // build them here on every processor, not later on those with walls
    // alone (a y split in three or more deadlocked there)
    (void)mesh.deltaCoeffs();

    for (direction m = 0; m < 3; ++m)
    {
        U_[m].setSize(nGhosted_, Zero);
        flux_[m].setSize(nGhosted_, Zero);
        rhs_[m].setSize(mesh.nCells(), Zero);
        Rold_[m].setSize(mesh.nCells(), Zero);
    }
    s_.setSize(nGhosted_, Zero);
    div_.setSize(mesh.nCells(), Zero);
    if (convection_)
    {
        for (direction d = 0; d < 3; ++d)
        {
            for (direction m = 0; m < 3; ++m)
            {
                D_[d][m].setSize(nGhosted_, Zero);
            }
        }
    }

    Info<< "Stage operators: cartesian ((i,j,k) stencils, direct FFT"
        << " Helmholtz and Poisson solves; the fvSolution solvers p and U"
        << " are not used)" << endl;
    if (convection_ == 0)
    {
        Info<< "Convection: linear (face values (u_P + u_N)/2)" << endl;
    }
    else if (convection_ == 1)
    {
        Info<< "Convection: cubic (the face values of fvSchemes Gauss cubic)"
            << endl;
    }
    else if (convection_ == 2)
    {
        Info<< "Convection: fourthOrder (face values (7 u_P + 7 u_N - u_PP"
            << " - u_NN)/12)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cartesianStage::courantLimit() const
{
    // max over k dx of the face-value derivative's k' dx: sin for linear,
    // 1.25 sin - 0.125 sin 2 for cubic, 4/3 sin - 1/6 sin 2 for fourthOrder
    static const scalar kMax[3] = {1.0, 1.27394, 1.37222};
    return std::sqrt(3.0)/kMax[convection_];
}


// ************************************************************************* //
