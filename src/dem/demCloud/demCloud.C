// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demCloud: soft-sphere DEM, construction, the rebuild and the substeps
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "checkedInput.H"
#include "initialParticles.H"
#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}

const Foam::scalar Foam::demCloud::maxOverlapFraction_ = 0.5;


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
}


Foam::FixedList<bool, 3> Foam::demCloud::periodicDirs(const cartesianGrid& grid)
{
    FixedList<bool, 3> p;
    for (direction d = 0; d < 3; ++d)
    {
        p[d] = grid.periodic(d);
    }
    return p;
}


Foam::labelList Foam::demCloud::walls(const cartesianGrid& grid)
{
    DynamicList<label> walls;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.periodic(d))
        {
            walls.append(d);
        }
    }
    return labelList(walls);
}


void Foam::demCloud::rebuild()
{
    // Wrap into the domain (only here, so that images stay consistent)
    vectorField& x = particles_.x();
    forAll(x, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                const scalar L = hi_[d] - lo_[d];
                if (x[i][d] >= hi_[d])
                {
                    x[i][d] -= L;
                }
                else if (x[i][d] < lo_[d])
                {
                    x[i][d] += L;
                }
            }
        }
    }
    ghosts_.migrate(particles_, *contact_);
    lists_.sort(particles_, ghosts_.kept());
    // Particles arriving bring their external forces
    verlet_.setExternal(particles_);
    ghosts_.select(particles_, lists_.cutoff());
    ghosts_.update(particles_);
    lists_.build(particles_, ghosts_, *contact_);
    // No contact sums yet
    contacts_.clear(particles_.size());
    ghosts_.keepUsed(lists_.ghostPairG());
    lists_.rebuilt(particles_);
    ++nRebuilds_;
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
    lo_(grid_.origin()),
    hi_(grid_.origin() + cmptMultiply(grid_.spacing(), vector(grid_.nCells()))),
    periodic_(periodicDirs(grid_)),
    wallDirs_(walls(grid_)),
    particles_(),
    ghosts_(grid_),
    lists_(lo_, hi_, periodic_, wallDirs_),
    contacts_(lo_, hi_, wallDirs_),
    verlet_(),
    contactForcesRead_(false),
    dt_(0),
    nRebuilds_(0),
    dMin_(0),
    wallTime_(Zero),
    particleSteps_(0)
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
    checkCentres(source);
    const labelList fileId(particles_.id());
    particles_.setDerived(*contact_);
    prescribeMotion(0);

    rebuild();
    checkPairs(source, fileId);
    dMin_ = returnReduce
    (
        particles_.size() ? min(particles_.d()) : GREAT, minOp<scalar>()
    );
    if (!restart || !contactForcesRead_)
    {
        contactForces();
    }

    label nFixed = 0;
    for (const bool f : particles_.fixed())
    {
        nFixed += f;
    }
    Info<< "demCloud " << name_ << ": " << nParticles() << " particles ("
        << returnReduce(nFixed, sumOp<label>()) << " fixed)"
        << (restart ? " read from time " : " created at time ")
        << mesh.time().timeName() << nl;
    contact_->writeInfo(Info);
    Info<< "    substeps per step: ";
    if (props_.nSubSteps())
    {
        Info<< props_.nSubSteps();
    }
    else
    {
        Info<< "auto (" << nSubSteps(mesh.time().deltaTValue())
            << " for deltaT " << mesh.time().deltaTValue() << ")";
    }
    Info<< (holdAll_ ? "; all particles held fixed" : "");
    if (props_.prescribed())
    {
        Info<< "; mobile particles move with U " << props_.prescribedU()
            << " and omega " << props_.prescribedOmega();
    }
    Info<< nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::requireReach(const scalar r)
{
    ghosts_.exchange().require(r + 0.5*lists_.skin());
}


Foam::label Foam::demCloud::nSubSteps(const scalar deltaT) const
{
    if (props_.nSubSteps())
    {
        return props_.nSubSteps();
    }
    scalar mMin = GREAT;
    forAll(particles_.d(), i)
    {
        mMin = min(mMin, mass(i));
    }
    reduce(mMin, minOp<scalar>());
    if (mMin == GREAT)
    {
        return 1;
    }
    const scalar Tc =
        min(contact_->duration(0.5*mMin), contact_->duration(mMin));
    return
        max
        (
            label(1),
            label(std::ceil(deltaT*props_.substepsPerContact()/Tc))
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
        dt_ = dt;
        verlet_.setExternal(particles_);

        // Velocity Verlet: half kick, drift; forces; half kick.  The
        // second half kick of a substep and the first of the next (the
        // same forces) are one pass with the force sums and the drift.
        typedef std::chrono::steady_clock clock;
        auto seconds = [](const clock::time_point& a, const clock::time_point& b)
        {
            return std::chrono::duration<scalar>(b - a).count();
        };
        clock::time_point t0 = clock::now();
        sumForces(dt, demIntegrator::stage::kickDrift);
        clock::time_point t1 = clock::now();
        wallTime_[1] += seconds(t0, t1);
        for (label s = 0; s < nSub; ++s)
        {
            t0 = t1;
            // The ghost messages travel during the list check's reduction
            ghosts_.send(particles_);
            const bool valid = lists_.valid(particles_, verlet_.maxSpeed());
            ghosts_.receive();
            if (!valid)
            {
                rebuild();
            }
            t1 = clock::now();
            wallTime_[valid ? 2 : 3] += seconds(t0, t1);
            pairForces(dt, s + 1 == nSub);
            clock::time_point t2 = clock::now();
            sumForces
            (
                dt,
                s + 1 < nSub
              ? demIntegrator::stage::kickKickDrift
              : demIntegrator::stage::kick
            );
            t0 = t1;
            t1 = clock::now();
            wallTime_[0] += seconds(t0, t2);
            wallTime_[1] += seconds(t2, t1);
        }
        particleSteps_ += scalar(nSub)*size();
    }
    report(holdAll_ ? 0 : nSub);
}


void Foam::demCloud::prescribeMotion(const scalar deltaT)
{
    if (!props_.prescribed() || holdAll_)
    {
        return;
    }
    demParticles& p = particles_;
    forAll(p.x(), i)
    {
        if (!p.fixed()[i])
        {
            p.U()[i] = props_.prescribedU();
            p.omega()[i] = props_.prescribedOmega();
            p.cs()[i].Up = p.U()[i];
            p.cs()[i].omegaP = p.omega()[i];
            p.x()[i] += deltaT*p.U()[i];
        }
    }
    if (deltaT > 0)
    {
        lists_.moved(deltaT*mag(props_.prescribedU()));
        if (lists_.moveBound() > 0.5*lists_.skin())
        {
            rebuild();
        }
    }
}


void Foam::demCloud::refresh()
{
    rebuild();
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
