// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demCloud: soft-sphere DEM, construction, the rebuild and the substeps
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "checkedInput.H"
#include "initialParticles.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::demCloud::createParticles()
{
    if (!dict_.isDict("initialParticles"))
    {
        FatalIOErrorInFunction(dict_)
            << "There is no particle state at time " << mesh_.time().timeName()
            << " and subdictionary 'initialParticles' is missing in "
            << dict_.name() << exit(FatalIOError);
    }
    initialParticles ip(dict_.subDict("initialParticles"), grid_);
    makeContactModel(max(ip.d()));
    ip.create(contact_->range());

    // Keep this processor's particles
    DynamicList<label> mine;
    forAll(ip.x(), i)
    {
        if (grid_.isLocal(ghosts_.cellIjk(ip.x()[i])))
        {
            mine.append(i);
        }
    }
    particles_.create
    (
        mine,
        scalarField(ip.d(), mine),
        vectorField(ip.x(), mine),
        boolList(UIndirectList<bool>(ip.fixed(), mine))
    );
}


void Foam::demCloud::makeContactModel(const scalar dMax)
{
    contactModel::reference ref;
    ref.diameter = dMax;
    const scalar rho = props_.netDensity();
    ref.weight = mag(rho)*constant::mathematical::pi/6*pow3(dMax)*mag(props_.g());
    ref.spacing = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.empty(d))
        {
            ref.spacing = max(ref.spacing, grid_.spacing()[d]);
        }
    }
    contact_ = contactModel::New(dict_, ref);
    verlet_.setWeight((rho/props_.rhoP())*props_.g(), props_.lanes());
    contacts_.setLaw(contact_->range(), props_.lanes());
    lists_.setup(dMax, contact_->range(), ghosts_.exchange());
    const neighbourExchange& exchange = ghosts_.exchange();
    const label me = Pstream::myProcNo();
    keys_.setup(lists_.cutoff(), exchange.boxLo(me), exchange.boxHi(me));
}


void Foam::demCloud::rebuild()
{
    // Wrap into the domain (only here, so that images stay consistent)
    domain_.wrap(particles_.x());
    ghosts_.migrate(particles_, *contact_);
    keys_.sort(particles_, ghosts_.kept());
    // Particles arriving bring their external forces
    verlet_.setExternal(particles_);
    ghosts_.select(particles_, lists_.cutoff());
    ghosts_.update(particles_);
    lists_.build(particles_, ghosts_, keys_, *contact_);
    // No contact sums yet
    contacts_.clear(particles_.size());
    ghosts_.keepUsed(lists_.ghostPairG());
    lists_.rebuilt(particles_);
    diagnostics_.rebuilt();
}


void Foam::demCloud::pairForces(const scalar dt, const bool diagnose)
{
    contacts_.evaluate
    (
        *contact_,
        particles_,
        lists_.jobs(particles_, ghosts_, dt),
        lists_.wallCandidates(),
        dt,
        diagnose
    );
}


void Foam::demCloud::sumForces
(
    const scalar dt,
    const demIntegrator::stage what
)
{
    verlet_.sum(particles_, contacts_, dt, what);
    if
    (
        what == demIntegrator::stage::kickDrift
     || what == demIntegrator::stage::kickKickDrift
    )
    {
        lists_.moved(dt*verlet_.maxSpeed());
    }
}


void Foam::demCloud::contactForces()
{
    pairForces(0, true);
    sumForces(0, demIntegrator::stage::forces);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCloud::demCloud(const fvMesh& mesh, const word& cloudName)
:
    mesh_(mesh),
    grid_(cartesianGrid::New(mesh)),
    name_(cloudName),
    dict_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    props_(dict_),
    holdAll_(props_.holdAll()),
    domain_(grid_),
    particles_(),
    files_(mesh, name_),
    ghosts_(grid_),
    keys_(domain_.lo(), domain_.hi()),
    lists_(domain_.lo(), domain_.hi(), domain_.periodic(), domain_.wallDirs()),
    contacts_(domain_.lo(), domain_.hi(), domain_.wallDirs()),
    verlet_(),
    check_(name_, dict_.name(), domain_, particles_, ghosts_, lists_),
    diagnostics_(props_, particles_, contacts_),
    contactForcesRead_(false)
{
    particles_.density(props_.rhoP());

    const bool restart = readState();
    if (!restart)
    {
        createParticles();
    }
    const string source
    (
        restart
      ? mesh.time().timeName()/"lagrangian"/name_
      : dict_.name() + " initialParticles"
    );
    particles_.completeState();
    check_.centres(contact_->range(), source);
    const labelList fileId(particles_.id());
    particles_.setDerived(*contact_);
    prescribeMotion(0);

    rebuild();
    check_.pairs(contact_->range(), source, fileId);
    check_.setSmallestDiameter();
    if (!restart || !contactForcesRead_)
    {
        contactForces();
    }

    diagnostics_.printStart
    (
        name_, restart, mesh.time(), *contact_,
        nSubSteps(mesh.time().deltaTValue()), holdAll_
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::requireReach(const scalar r)
{
    ghosts_.exchange().require(r + 0.5*lists_.skin());
}


Foam::label Foam::demCloud::nSubSteps(const scalar deltaT) const
{
    return
        props_.nSubSteps()
      ? props_.nSubSteps()
      : demIntegrator::nSubSteps
        (
            deltaT, props_.substepsPerContact(), particles_, *contact_
        );
}


void Foam::demCloud::evolve(const scalar deltaT)
{
    evolve(deltaT, nSubSteps(deltaT));
}


void Foam::demCloud::clearExternalImpulse()
{
    particles_.clearExternalImpulse();
}


void Foam::demCloud::evolve(const scalar deltaT, const label nSub)
{
    demParticles& p = particles_;
    p.Uold() = p.U();
    p.omegaOld() = p.omega();
    p.impulseF() += deltaT*p.fExt();
    p.impulseT() += deltaT*p.tExt();
    if (props_.prescribed() && !holdAll_)
    {
        prescribeMotion(deltaT);
    }
    else if (!holdAll_)
    {
        const scalar dt = deltaT/nSub;
        verlet_.setExternal(particles_);

        // Velocity Verlet: half kick, drift; forces; half kick.  The
        // second half kick of a substep and the first of the next (the
        // same forces) are one pass with the force sums and the drift.
        typedef demDiagnostics::part part;
        diagnostics_.startClock();
        sumForces(dt, demIntegrator::stage::kickDrift);
        diagnostics_.lap(part::integration);
        for (label s = 0; s < nSub; ++s)
        {
            // The ghost messages travel during the list check's reduction
            ghosts_.send(particles_);
            const bool valid = lists_.valid(particles_, verlet_.maxSpeed());
            ghosts_.receive();
            if (!valid)
            {
                rebuild();
            }
            diagnostics_.lap(valid ? part::listCheck : part::rebuilds);
            pairForces(dt, s + 1 == nSub);
            diagnostics_.lap(part::contacts);
            sumForces
            (
                dt,
                s + 1 < nSub
              ? demIntegrator::stage::kickKickDrift
              : demIntegrator::stage::kick
            );
            diagnostics_.lap(part::integration);
        }
        diagnostics_.substepped(nSub);
    }
    report(holdAll_ ? 0 : nSub);
}


void Foam::demCloud::prescribeMotion(const scalar deltaT)
{
    if (!props_.prescribed() || holdAll_)
    {
        return;
    }
    demIntegrator::prescribe
    (
        particles_, props_.prescribedU(), props_.prescribedOmega(), deltaT
    );
    if (deltaT > 0)
    {
        lists_.moved(deltaT*mag(props_.prescribedU()));
        if (lists_.moveBound() > 0.5*lists_.skin())
        {
            rebuild();
        }
    }
}


void Foam::demCloud::holdAll(const bool hold)
{
    if (hold && !holdAll_)
    {
        stop();
    }
    holdAll_ = hold;
}


void Foam::demCloud::stop()
{
    particles_.U() = Zero;
    particles_.omega() = Zero;
    particles_.Uold() = Zero;
    particles_.omegaOld() = Zero;
    for (contactState& c : particles_.cs())
    {
        c.Up = Zero;
        c.omegaP = Zero;
    }
    ghosts_.update(particles_);
    contactForces();
}


// ************************************************************************* //
