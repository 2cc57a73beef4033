// SPDX-License-Identifier: GPL-3.0-or-later
// What is solved (constant/couplingProperties: fluid, dem, fixedBed,
// coupled), the immersed boundaries and the particle equation of their
// spheres (constant/immersedBoundaryProperties), the cloud of the spheres;
// the fringe

immersedBoundary ibm(mesh, particleCoupling::keywords);
particleCoupling particleEqn(mesh, ibm);
const couplingMode coupling(mesh, ibm);
const bool immersed = coupling.immersed();

autoPtr<demCloud> particles;
if (coupling.particles())
{
    particles.reset(new demCloud(mesh, ibm.cloudName()));
    if (coupling.holdAll())
    {
        particles->holdAll(true);
    }
    if (immersed)
    {
        particleEqn.attach(particles());
    }
}

// A fringe region (constant/fringeProperties; none without it): the slab
// where the flow is driven back to a uniform stream
fringeRegion fringe(mesh);
if (immersed && fringe.active())
{
    const demParticles& owned = particles->particles();
    fringe.checkParticles
    (
        owned.x(), owned.d(), owned.id(),
        ibm.kernel().halfWidth(), ibm.kernel().type()
    );
}

// The explicit predictor u~ of a stage, which the forcing corrects
vectorField uTilde;
const bool forcing = immersed || fringe.active();

// Mode dem takes no fluid stages and writes no fluid fields
const label nFluidStages = coupling.fluid() ? lowStorageRK3::nStages : 0;
if (!coupling.fluid())
{
    U.writeOpt() = IOobject::NO_WRITE;
    p.writeOpt() = IOobject::NO_WRITE;
    phi.writeOpt() = IOobject::NO_WRITE;
}
