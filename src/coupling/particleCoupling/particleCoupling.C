// SPDX-License-Identifier: GPL-3.0-or-later
#include "particleCoupling.H"
#include "checkedInput.H"
#include "lowStorageRK3.H"
#include "clockTime.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::particleCoupling::keywords
({
    "volumeSamples", "virtualMass", "innerFluid"
});

const Foam::scalar Foam::particleCoupling::minDensityRatio = 0.3;
const Foam::scalar Foam::particleCoupling::minRigidRatio = 1.2;

namespace
{
    //- The treatments of the fluid inside free spheres
    const Foam::Enum<int> innerFluidNames({{0, "integral"}, {1, "rigid"}});
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    immersedBoundary& ibm
)
:
    mesh_(mesh),
    ibm_(ibm),
    virtualMass_(1),
    rigidInner_(false),
    h_(ibm.grid().spacing().x()),
    inner_
    (
        ibm,
        checkedInput::getOrDefault<label>
        (
            ibm.dict(), "volumeSamples", 4, 1, 16
        )
    ),
    wallTime_(0)
{
    // Empty without the file (the forcing checked it): the defaults
    const IOdictionary& dict = ibm.dict();
    virtualMass_ =
        checkedInput::getOrDefault<scalar>(dict, "virtualMass", 1, 0, 4);
    rigidInner_ =
        dict.found("innerFluid", keyType::LITERAL)
     && checkedInput::getEnum(dict, "innerFluid", innerFluidNames) == 1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleCoupling::attach(const demCloud& cloud)
{
    ibm_.attach(cloud);
    if (!ibm_.perStage())
    {
        return;
    }
    label nFree = 0;
    scalar dMin = GREAT;
    const demParticles& p = cloud.particles();
    forAll(p.fixed(), i)
    {
        nFree += !p.fixed()[i];
        dMin = p.fixed()[i] ? dMin : min(dMin, p.d()[i]);
    }
    reduce(nFree, sumOp<label>());
    reduce(dMin, minOp<scalar>());

    const word& dictName = ibm_.dict().name();
    const scalar ratio = cloud.rhoP()/max(cloud.rhoF(), VSMALL);
    if (rigidInner_ && ratio < minRigidRatio)
    {
        FatalErrorInFunction
            << setprecision(6) << "The density ratio rhoP/rhoF = " << ratio
            << " of the free particles of cloud " << cloud.name()
            << " (keywords rhoP and rhoF in constant/" << cloud.name()
            << "Properties) is below " << minRigidRatio << ", the lowest"
            << " at which 'innerFluid rigid' (" << dictName << ") is"
            << " stable: use innerFluid integral" << exit(FatalError);
    }
    if (ratio < minDensityRatio)
    {
        FatalErrorInFunction
            << setprecision(6) << "The density ratio rhoP/rhoF = " << ratio
            << " of the "
            << nFree << " free particles of cloud " << cloud.name()
            << " (keywords rhoP and rhoF in constant/" << cloud.name()
            << "Properties) is below " << minDensityRatio << ", the lowest"
            << " at which the coupling is stable" << exit(FatalError);
    }
    // Measured (tests/validation/laminarBedload/README.md): over a bed at
    // rhoP/rhoF 2.5 and D/h 8 the rigid inner fluid diverges with 2 passes
    // (virtual mass 0 and 1, retraction 0 and 0.3), not with 1
    if (rigidInner_ && ibm_.nPasses() > 1)
    {
        WarningInFunction
            << "innerFluid rigid with nPasses " << ibm_.nPasses() << " ("
            << dictName << "): with multi-direct forcing the rigid inner "
            << "fluid can diverge in a bed (it did at density ratio 2.5 and "
            << "8 cells per diameter); Uhlmann's (2005) forcing, nPasses 1 "
            << "and retraction 0, which the approximation belongs to, ran "
            << "stably there" << endl;
    }
    // Measured (tutorials/ibmDemFoam/TO1/README.md): a released bed at
    // D/h 5 diverges with virtual mass 1, not with 2 or 3; at D/h 10 1 holds
    if (!rigidInner_ && dMin/h_ < 8 && virtualMass_ < 2)
    {
        WarningInFunction
            << "Free spheres of " << dMin/h_ << " cells per diameter with "
            << "virtualMass " << virtualMass_ << " (" << dictName
            << "): in a dense bed below 8 cells per diameter the coupling "
            << "can diverge; virtualMass 2-3 kept such a bed stable" << endl;
    }
    Info<< "Immersed boundaries: " << nFree << " free spheres (density"
        << " ratio " << ratio << ") move at every stage, the fluid inside"
        << " them ";
    if (rigidInner_)
    {
        Info<< "moving with them (innerFluid rigid)" << nl << endl;
    }
    else
    {
        Info<< "sampled at " << inner_.volumeSamples() << "^2 chords per cell,"
            << " virtual mass " << virtualMass_ << nl << endl;
    }
}


void Foam::particleCoupling::endStep(demCloud& cloud) const
{
    const scalar rhoF = cloud.rhoF();
    cloud.externalForce() = rhoF*ibm_.force();
    cloud.externalTorque() = rhoF*ibm_.torque();
}


void Foam::particleCoupling::beginStage
(
    demCloud& cloud,
    const vectorField& u,
    const label stage,
    const scalar dt
)
{
    clockTime clock;
    if (stage == 0)
    {
        cloud.clearExternalImpulse();
    }
    wallTime_ += clock.timeIncrement();
    ibm_.beginStage(cloud, dt);
    clock.timeIncrement();
    if (!rigidInner_)
    {
        inner_.beginStage(u, stage);
    }
    wallTime_ += clock.timeIncrement();
}


void Foam::particleCoupling::endStage
(
    demCloud& cloud,
    const vectorField& u,
    const label stage,
    const scalar dt
)
{
    clockTime clock;
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    List<vector> P(bodies.size(), Zero), L(bodies.size(), Zero);
    const scalar dtk = 2*lowStorageRK3::alpha[stage]*dt;
    if (!rigidInner_)
    {
        inner_.change(u, dtk, P, L);
    }
    // The stage's impulse J = rhoF (-dt sum F dV + d(int u)) with the
    // virtual mass C: (M) Du = J + C Du_old + (W + contacts) with
    // M = m_p + C (- m_f with the rigid inner fluid).  The DEM applies W and
    // the contacts to m_p itself, so the cloud gets the impulse
    // I = (m_p J + m_f m_p Du_old + (C - m_f) I_old)/M, with the last
    // stage's W + contacts = m_p Du_old - I_old: a bed at rest then carries
    // its whole weight on its contacts (with W alone in the balance the
    // fluid held C/M of it: 55% at C_v 3, rhoP/rhoF 2.5)
    const scalar rhoF = cloud.rhoF();
    const scalar dtkOld =
        stage > 0
      ? 2*lowStorageRK3::alpha[stage - 1]*dt
      : 2*lowStorageRK3::alpha[2]*mesh_.time().deltaT0Value();
    const scalar massRatio = virtualMass_*rhoF/cloud.rhoP();
    const vectorField& force = ibm_.force();
    const vectorField& torque = ibm_.torque();
    vectorField& fExt = cloud.externalForce();
    vectorField& tExt = cloud.externalTorque();
    const demParticles& p = cloud.particles();
    forAll(bodies, bi)
    {
        const immersedBoundary::body& b = bodies[bi];
        const label i = b.local;
        if (i < 0 || !b.free)
        {
            continue;
        }
        const vector J(rhoF*(dt*force[i] + P[bi]));
        const vector H(rhoF*(dt*torque[i] + L[bi]));
        const scalar m = p.mass(i), I = p.inertia(i);
        const scalar C = massRatio*m, Cr = massRatio*I;
        const scalar mf = rigidInner_ ? rhoF/cloud.rhoP()*m : 0;
        const scalar If = rigidInner_ ? rhoF/cloud.rhoP()*I : 0;
        const vector dU(p.U()[i] - p.Uold()[i]);
        const vector dOmega(p.omega()[i] - p.omegaOld()[i]);
        const vector impulse
        (
            (m*J + mf*m*dU + (C - mf)*dtkOld*fExt[i])/(m + C - mf)
        );
        const vector angularImpulse
        (
            (I*H + If*I*dOmega + (Cr - If)*dtkOld*tExt[i])/(I + Cr - If)
        );
        fExt[i] = impulse/dtk;
        tExt[i] = angularImpulse/dtk;
    }
    wallTime_ += clock.elapsedTime();
}


// ************************************************************************* //
