// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    solidPhase: phi_p, its spanwise average and the bed interface
\*---------------------------------------------------------------------------*/

#include "solidPhase.H"
#include "sphereVolumeFraction.H"
#include "bedProfile.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidPhase, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    tmp<volScalarField> makeField(const fvMesh& mesh, const word& name)
    {
        return tmp<volScalarField>::New
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            calculatedFvPatchScalarField::typeName
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidPhase::solidPhase(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, solidPhase>(mesh),
    mesh_(mesh),
    grid_(cartesianGrid::New(mesh)),
    timeIndex_(-1),
    time_(0),
    threshold_(-1),
    phi_(makeField(mesh, "phi_p")),
    phiZ_(makeField(mesh, "phi_pz"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidPhase::update
(
    const word& cloudName,
    const scalar threshold
) const
{
    const label index = mesh_.time().timeIndex();
    const scalar t = mesh_.time().value();
    if
    (
        state_.valid() && index == timeIndex_ && t == time_
     && cloudName == cloudName_ && threshold == threshold_
    )
    {
        return;
    }
    timeIndex_ = index;
    time_ = t;
    cloudName_ = cloudName;
    threshold_ = threshold;
    state_.reset(new particleState(mesh_, cloudName));
    const particleState& state = state_();

    const sphereVolumeFraction fractions(grid_);
    scalarField& phi = phi_.primitiveFieldRef();
    phi = Zero;
    forAll(state.d(), p)
    {
        fractions.add(state.x()[p], state.d()[p], phi);
    }
    phi = min(phi, scalar(1));
    phi_.correctBoundaryConditions();
    phi_.instance() = mesh_.time().timeName();
    phiZ_.instance() = mesh_.time().timeName();

    // Spanwise sums of the local cells, summed over the processors
    const labelVector& n = grid_.nCells();
    spanwise_.setSize(n.x()*n.y());
    spanwise_ = Zero;
    forAll(phi, celli)
    {
        const labelVector c(grid_.ijk(celli));
        spanwise_[c.x() + n.x()*c.y()] += phi[celli];
    }
    reduce(spanwise_, sumOp<scalarField>());
    spanwise_ /= n.z();

    scalarField& phiZ = phiZ_.primitiveFieldRef();
    forAll(phiZ, celli)
    {
        const labelVector c(grid_.ijk(celli));
        phiZ[celli] = spanwise_[c.x() + n.x()*c.y()];
    }
    phiZ_.correctBoundaryConditions();

    bedHeight_.setSize(n.x());
    scalarList column(n.y());
    forAll(bedHeight_, i)
    {
        forAll(column, j)
        {
            column[j] = spanwise_[i + n.x()*j];
        }
        bedHeight_[i] = bedProfile::interfaceHeight
        (
            column, grid_.origin().y(), grid_.spacing().y(), threshold
        );
    }
}


void Foam::solidPhase::write() const
{
    phi_.write();
    phiZ_.write();
}


// ************************************************************************* //
