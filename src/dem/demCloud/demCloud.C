/*---------------------------------------------------------------------------*\
    demCloud: soft-sphere DEM, construction, the rebuild and the substeps
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "checkedInput.H"
#include "initialParticles.H"
#include "demLanes.H"
#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::demCloud::readVectorise()
{
    // yes: the widest kernel of this CPU; a named one must be there
    typedef demLanes::isa isa;
    const word w(dict_.getOrDefault<word>("vectorise", "yes"));
    const wordList yes({"yes", "on", "true"}), no({"no", "off", "false"});
    isa k = isa::none;
    if (yes.found(w))
    {
        k = demLanes::widest();
    }
    else if (w == "avx2" || w == "avx512")
    {
        k = w == "avx2" ? isa::avx2 : isa::avx512;
        if (!demLanes::cpuHas(k))
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword 'vectorise' in dictionary " << dict_.name()
                << " is " << w << ", which this CPU does not have; allowed"
                << " here: yes, no"
                << (demLanes::cpuHas(isa::avx2) ? ", avx2" : "")
                << exit(FatalIOError);
        }
    }
    else if (!no.found(w))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'vectorise' in dictionary " << dict_.name()
            << " is " << w << "; allowed values are yes (the widest contact"
            << " kernel of the CPU), no (none), avx2, avx512"
            << exit(FatalIOError);
    }
    lanes_ = demLanes::lanes(k);
}


void Foam::demCloud::readDict()
{
    checkedInput::checkKeywords
    (
        dict_,
        {
            "rhoP", "rhoF", "g", "buoyancy", "nSubSteps",
            "substepsPerContact", "holdAll", "vectorise", "contactModel",
            contactModel::modelType(dict_) + "Coeffs",
            "initialParticles", "settle", "prescribedMotion"
        }
    );
    const scalar inf = checkedInput::inf;
    rhoP_ = checkedInput::get<scalar>(dict_, "rhoP", 0, inf, true);
    rhoF_ = checkedInput::get<scalar>(dict_, "rhoF", 0, inf);
    if (!dict_.found("g", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'g' (gravity vector [m/s^2], e.g. (0 -9.81 0)) is"
            << " missing in dictionary " << dict_.name() << exit(FatalIOError);
    }
    g_ = dict_.get<vector>("g");
    buoyancy_ = checkedInput::getSwitch(dict_, "buoyancy");
    holdAll_ = checkedInput::getSwitchOrDefault(dict_, "holdAll", false);
    readVectorise();
    readPrescribedMotion();
    substepsPerContact_ =
        checkedInput::getOrDefault<scalar>(dict_, "substepsPerContact", 10, 1, inf);

    // auto, or a count
    const std::string allowed("auto or an integer in [1, inf)");
    if (!dict_.found("nSubSteps", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'nSubSteps' is missing in dictionary " << dict_.name()
            << "; give " << allowed.c_str() << exit(FatalIOError);
    }
    ITstream& is = dict_.lookup("nSubSteps");
    const token t(is);
    if (t.isWord() && t.wordToken() == "auto")
    {
        nSubSteps_ = 0;
    }
    else if (t.isLabel() && t.labelToken() >= 1)
    {
        nSubSteps_ = t.labelToken();
    }
    else
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'nSubSteps' in dictionary " << dict_.name() << " is "
            << t.info() << "; allowed: " << allowed.c_str()
            << exit(FatalIOError);
    }
}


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
    const scalar rho = buoyancy_ ? rhoP_ - rhoF_ : rhoP_;
    ref.weight = mag(rho)*constant::mathematical::pi/6*pow3(dMax)*mag(g_);
    ref.spacing = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.empty(d))
        {
            ref.spacing = max(ref.spacing, grid_.spacing()[d]);
        }
    }
    contact_ = contactModel::New(dict_, ref);
    verlet_.setWeight((rho/rhoP_)*g_, lanes_);
    contacts_.setLaw(contact_->range(), lanes_);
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
    rhoP_(0),
    rhoF_(0),
    g_(Zero),
    buoyancy_(false),
    holdAll_(false),
    prescribed_(false),
    prescribedU_(Zero),
    prescribedOmega_(Zero),
    lanes_(0),
    nSubSteps_(0),
    substepsPerContact_(10),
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
    wallTime_(Zero),
    particleSteps_(0)
{
    readDict();
    particles_.density(rhoP_);

    const bool restart = readState();
    if (!restart)
    {
        createParticles();
    }
    particles_.completeState();
    particles_.setDerived(*contact_);
    prescribeMotion(0);

    rebuild();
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
    if (nSubSteps_)
    {
        Info<< nSubSteps_;
    }
    else
    {
        Info<< "auto (" << nSubSteps(mesh.time().deltaTValue())
            << " for deltaT " << mesh.time().deltaTValue() << ")";
    }
    Info<< (holdAll_ ? "; all particles held fixed" : "");
    if (prescribed_)
    {
        Info<< "; mobile particles move with U " << prescribedU_
            << " and omega " << prescribedOmega_;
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
    if (nSubSteps_)
    {
        return nSubSteps_;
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
    return max(label(1), label(std::ceil(deltaT*substepsPerContact_/Tc)));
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
    if (prescribed_ && !holdAll_)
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


void Foam::demCloud::readPrescribedMotion()
{
    prescribed_ = dict_.found("prescribedMotion", keyType::LITERAL);
    if (!prescribed_)
    {
        return;
    }
    if (!dict_.isDict("prescribedMotion"))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'prescribedMotion' in dictionary " << dict_.name()
            << " must be a dictionary { U (ux uy uz); omega (wx wy wz); }"
            << exit(FatalIOError);
    }
    const dictionary& pm = dict_.subDict("prescribedMotion");
    checkedInput::checkKeywords(pm, {"U", "omega"});
    for (const word key : {"U", "omega"})
    {
        if (!pm.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(pm)
                << "Keyword '" << key << "' (a vector) is missing in"
                << " dictionary " << pm.name() << exit(FatalIOError);
        }
    }
    prescribedU_ = pm.get<vector>("U");
    prescribedOmega_ = pm.get<vector>("omega");
}


void Foam::demCloud::prescribeMotion(const scalar deltaT)
{
    if (!prescribed_ || holdAll_)
    {
        return;
    }
    demParticles& p = particles_;
    forAll(p.x(), i)
    {
        if (!p.fixed()[i])
        {
            p.U()[i] = prescribedU_;
            p.omega()[i] = prescribedOmega_;
            p.cs()[i].Up = p.U()[i];
            p.cs()[i].omegaP = p.omega()[i];
            p.x()[i] += deltaT*p.U()[i];
        }
    }
    if (deltaT > 0)
    {
        lists_.moved(deltaT*mag(prescribedU_));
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
