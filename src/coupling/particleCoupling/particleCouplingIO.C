// SPDX-License-Identifier: GPL-3.0-or-later
#include "particleCoupling.H"
#include "IOField.H"
#include "cloud.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleCoupling::write(const demCloud& cloud) const
{
    if (!ibm_.active() || !mesh_.time().writeTime())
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
    const bool perStage = ibm_.perStage();
    const scalar rdt = 1/mesh_.time().deltaTValue();
    const demParticles& p = cloud.particles();
    IOField<vector>
    (
        io("hydroForce"),
        perStage ? vectorField(rdt*p.impulseF()) : p.fExt()
    ).write();
    IOField<vector>
    (
        io("hydroTorque"),
        perStage ? vectorField(rdt*p.impulseT()) : p.tExt()
    ).write();
}


void Foam::particleCoupling::writeTiming(Ostream& os) const
{
    const scalar markerPasses = ibm_.markerPasses();
    if (!ibm_.active() || !ibm_.perStage() || markerPasses == 0)
    {
        return;
    }
    os  << "Particle coupling, wall time per marker-pass (this processor):"
        << nl
        << "    fluid inside free spheres and their forces: "
        << 1e9*wallTime_/markerPasses << " ns" << endl;
}


// ************************************************************************* //
