#include "immersedBoundary.H"
#include "IOField.H"
#include "cloud.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::write(const demCloud& cloud) const
{
    if (!active_ || !mesh_.time().writeTime())
    {
        return;
    }
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name,
            mesh_.time().timeName(),
            cloud::prefix/cloud.name(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        );
    };
    // Free spheres: the mean over the step's stages
    const scalar rdt = 1/mesh_.time().deltaTValue();
    IOField<vector>
    (
        io("hydroForce"),
        perStage_ ? vectorField(rdt*cloud.externalImpulse()) : cloud.externalForce()
    ).write();
    IOField<vector>
    (
        io("hydroTorque"),
        perStage_
      ? vectorField(rdt*cloud.externalAngularImpulse())
      : cloud.externalTorque()
    ).write();
}


void Foam::immersedBoundary::report(Ostream& os) const
{
    if (!active_)
    {
        return;
    }
    os  << "Immersed boundaries: " << nMarkersOwned_ << " markers,"
        << " residual |U_d - U| max " << residualMax_
        << " rms " << residualRms_ << endl;
}


void Foam::immersedBoundary::writeTiming(Ostream& os) const
{
    if (!active_ || markerPasses_ == 0)
    {
        return;
    }
    const char* parts[4] =
    {
        "markers and exchange of spheres", "interpolation and exchange",
        "spreading", "fluid inside free spheres and their forces"
    };
    os  << "Immersed boundaries, wall time per marker-pass (this processor, "
        << markerPasses_ << " marker-passes):" << nl;
    for (label i = 0; i < 4; ++i)
    {
        os  << "    " << parts[i] << ": "
            << 1e9*wallTime_[i]/markerPasses_ << " ns" << nl;
    }
    os  << "    of which waiting for other processors' partial sums: "
        << 1e9*waitTime_/markerPasses_ << " ns" << nl
        << "    total: "
        << 1e9*(wallTime_[0] + wallTime_[1] + wallTime_[2] + wallTime_[3])
           /markerPasses_
        << " ns" << endl;
}


// ************************************************************************* //
