/*---------------------------------------------------------------------------*\
    demCloud: soft-sphere DEM, construction and time integration
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "checkedInput.H"
#include "initialParticles.H"
#include "demCloudContactKernel.H"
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
    typedef demKernel::isa isa;
    const word w(dict_.getOrDefault<word>("vectorise", "yes"));
    const wordList yes({"yes", "on", "true"}), no({"no", "off", "false"});
    isa k = isa::none;
    if (yes.found(w))
    {
        k = demKernel::widest();
    }
    else if (w == "avx2" || w == "avx512")
    {
        k = w == "avx2" ? isa::avx2 : isa::avx512;
        if (!demKernel::cpuHas(k))
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword 'vectorise' in dictionary " << dict_.name()
                << " is " << w << ", which this CPU does not have; allowed"
                << " here: yes, no"
                << (demKernel::cpuHas(isa::avx2) ? ", avx2" : "")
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
    lanes_ = demKernel::lanes(k);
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
        if (grid_.isLocal(cellIjk(ip.x()[i])))
        {
            mine.append(i);
        }
    }
    id_ = mine;
    d_ = scalarField(ip.d(), mine);
    x_ = vectorField(ip.x(), mine);
    fixed_ = boolList(UIndirectList<bool>(ip.fixed(), mine));
    U_.setSize(mine.size(), Zero);
    omega_.setSize(mine.size(), Zero);
    fc_.setSize(mine.size(), Zero);
    tc_.setSize(mine.size(), Zero);
    const contactState rest{vector::zero, vector::zero, 0, 0};
    cs_.setSize(mine.size(), rest);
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
    gEff_ = (rho/rhoP_)*g_;
    rMax_ = 0.5*dMax;
    skin_ = 0.1*dMax;
    candidateMargin_ = 0.1*skin_;
    cutoff_ = dMax + contact_->range() + skin_;
    exchange_.require(cutoff_);
    for (direction d = 0; d < 3; ++d)
    {
        // Until the next rebuild a particle moves less than half the skin
        const scalar reach = rMax_ + contact_->range() + 0.5*skin_;
        const scalar margin = 1e-9*(mag(lo_[d]) + mag(hi_[d]) + reach);
        wallLo_[d] = periodic_[d] ? -GREAT : lo_[d] + reach + margin;
        wallHi_[d] = periodic_[d] ? GREAT : hi_[d] - reach - margin;
    }

    // The key grid over the domain, and its cells over this processor's box
    const label me = Pstream::myProcNo();
    for (direction d = 0; d < 3; ++d)
    {
        const scalar L = hi_[d] - lo_[d];
        keyCells_[d] = max(label(1), label(L/cutoff_));
        keyCellSize_[d] = L/keyCells_[d];
    }
    keyLo_ = keyCell(exchange_.boxLo(me));
    keyHi_ = keyCell(exchange_.boxHi(me));

    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d] && hi_[d] - lo_[d] < cutoff_)
        {
            FatalErrorInFunction
                << "The periodic length " << hi_[d] - lo_[d] << " in"
                << " direction " << label(d) << " is shorter than 1.1 times"
                << " the largest diameter plus the force range (" << cutoff_ << ");"
                << " enlarge the domain" << exit(FatalError);
        }
    }
}


namespace
{
    //- a = a[order] through scratch (swapped in: no allocation when the
    //  size stays)
    template<class ListType, class T>
    void permute
    (
        ListType& a,
        const Foam::labelUList& order,
        Foam::List<T>& scratch
    )
    {
        scratch.setSize(order.size());
        forAll(order, k)
        {
            scratch[k] = a[order[k]];
        }
        a.swap(scratch);
    }
}


void Foam::demCloud::subset(const labelUList& keep)
{
    permute(id_, keep, scratchL_);
    permute(d_, keep, scratchS_);
    permute(x_, keep, scratchV_);
    permute(U_, keep, scratchV_);
    permute(omega_, keep, scratchV_);
    permute(fixed_, keep, scratchB_);
    permute(fExt_, keep, scratchV_);
    permute(tExt_, keep, scratchV_);
    permute(Uold_, keep, scratchV_);
    permute(omegaOld_, keep, scratchV_);
    permute(impulseF_, keep, scratchV_);
    permute(impulseT_, keep, scratchV_);
    permute(fc_, keep, scratchV_);
    permute(tc_, keep, scratchV_);
    permute(cs_, keep, scratchC_);
    permute(key_, keep, scratchK_);
    // The derived values move with their particles (cheaper than anew)
    scalarField* derived[6] =
        {&radius_, &mass_, &invMass_, &invInertia_, &wallCn_, &wallCt_};
    for (scalarField* f : derived)
    {
        permute(*f, keep, scratchS_);
    }
}


void Foam::demCloud::setDerived(const label start)
{
    const label n = size();
    radius_.setSize(n);
    mass_.setSize(n);
    invMass_.setSize(n);
    invInertia_.setSize(n);
    wallCn_.setSize(n);
    wallCt_.setSize(n);
    for (label i = start; i < n; ++i)
    {
        contact_->damping(mass(i), wallCn_[i], wallCt_[i]);
        radius_[i] = 0.5*d_[i];
        mass_[i] = mass(i);
        invMass_[i] = fixed_[i] ? 0 : 1/mass_[i];
        invInertia_[i] = fixed_[i] ? 0 : 1/inertia(i);
    }
}


Foam::labelVector Foam::demCloud::cellIjk(const point& p) const
{
    labelVector ijk;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (p[d] - lo_[d])/grid_.spacing()[d];
        ijk[d] = label(std::floor(max(scalar(0), min(s, grid_.nCells()[d] - 0.5))));
    }
    return ijk;
}


Foam::label Foam::demCloud::ownerOf(const point& p) const
{
    const labelVector ijk(cellIjk(p));
    const List<cartesianGrid::box>& boxes = exchange_.procBoxes().boxes();
    forAll(boxes, proci)
    {
        bool inside = true;
        for (direction d = 0; d < 3; ++d)
        {
            const label i = ijk[d] - boxes[proci].start[d];
            inside = inside && i >= 0 && i < boxes[proci].size[d];
        }
        if (inside)
        {
            return proci;
        }
    }
    return Pstream::myProcNo();
}


void Foam::demCloud::setExternal()
{
    fExtZero_ = true;
    tExtZero_ = true;
    forAll(fExt_, i)
    {
        fExtZero_ = fExtZero_ && fExt_[i] == vector::zero;
        tExtZero_ = tExtZero_ && tExt_[i] == vector::zero;
    }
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
    exchange_(grid_, 0),
    skin_(0),
    cutoff_(0),
    keyCells_(Zero),
    keyCellSize_(Zero),
    keyLo_(Zero),
    keyHi_(Zero),
    gEff_(Zero),
    fExtZero_(true),
    tExtZero_(true),
    dt_(0),
    ghostRequests_(-1),
    candidatesFound_(false),
    candidateMove_(0),
    candidateMargin_(0),
    moveBound_(0),
    localMaxSpeed_(0),
    maxSpeed_(0),
    rMax_(0),
    wallLo_(Zero),
    wallHi_(Zero),
    nRebuilds_(0),
    contactForcesRead_(false),
    wallTime_(Zero),
    particleSteps_(0),
    nContacts_(0),
    maxOverlap_(0),
    elasticEnergy_(0),
    nLimited_(0)
{
    readDict();

    DynamicList<label> walls;
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = grid_.periodic(d);
        if (!periodic_[d])
        {
            walls.append(d);
        }
    }
    wallDirs_.transfer(walls);

    const bool restart = readState();
    if (!restart)
    {
        createParticles();
    }
    fExt_.setSize(size(), Zero);
    tExt_.setSize(size(), Zero);
    if (Uold_.size() != size())
    {
        Uold_ = U_;
        omegaOld_ = omega_;
    }
    clearExternalImpulse();
    forAll(cs_, i)
    {
        cs_[i].Up = U_[i];
        cs_[i].omegaP = omega_[i];
    }
    setDerived();
    prescribeMotion(0);

    rebuild();
    if (!restart || !contactForcesRead_)
    {
        contactForces();
    }

    label nFixed = 0;
    forAll(fixed_, i)
    {
        nFixed += fixed_[i];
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
    exchange_.require(r + 0.5*skin_);
}


Foam::label Foam::demCloud::nSubSteps(const scalar deltaT) const
{
    if (nSubSteps_)
    {
        return nSubSteps_;
    }
    scalar mMin = GREAT;
    forAll(d_, i)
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
    impulseF_.setSize(size());
    impulseT_.setSize(size());
    impulseF_ = Zero;
    impulseT_ = Zero;
}


void Foam::demCloud::evolve(const scalar deltaT, const label nSub)
{
    Uold_ = U_;
    omegaOld_ = omega_;
    impulseF_ += deltaT*fExt_;
    impulseT_ += deltaT*tExt_;
    if (prescribed_ && !holdAll_)
    {
        prescribeMotion(deltaT);
    }
    else if (!holdAll_)
    {
        const scalar dt = deltaT/nSub;
        dt_ = dt;
        setExternal();

        // Velocity Verlet: half kick, drift; forces; half kick.  The
        // second half kick of a substep and the first of the next (the
        // same forces) are one pass with the force sums and the drift.
        typedef std::chrono::steady_clock clock;
        auto seconds = [](const clock::time_point& a, const clock::time_point& b)
        {
            return std::chrono::duration<scalar>(b - a).count();
        };
        clock::time_point t0 = clock::now();
        sumForces(dt, stage::kickDrift);
        clock::time_point t1 = clock::now();
        wallTime_[1] += seconds(t0, t1);
        for (label s = 0; s < nSub; ++s)
        {
            t0 = t1;
            // The ghost messages travel during the list check's reduction
            sendGhosts();
            const bool valid = listsValid();
            receiveGhosts();
            if (!valid)
            {
                rebuild();
            }
            t1 = clock::now();
            wallTime_[valid ? 2 : 3] += seconds(t0, t1);
            pairForces(dt, s + 1 == nSub);
            clock::time_point t2 = clock::now();
            sumForces(dt, s + 1 < nSub ? stage::kickKickDrift : stage::kick);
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
    forAll(x_, i)
    {
        if (!fixed_[i])
        {
            U_[i] = prescribedU_;
            omega_[i] = prescribedOmega_;
            cs_[i].Up = U_[i];
            cs_[i].omegaP = omega_[i];
            x_[i] += deltaT*U_[i];
        }
    }
    if (deltaT > 0)
    {
        moveBound_ += deltaT*mag(prescribedU_);
        if (moveBound_ > 0.5*skin_)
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
    U_ = Zero;
    omega_ = Zero;
    Uold_ = Zero;
    omegaOld_ = Zero;
    for (contactState& c : cs_)
    {
        c.Up = Zero;
        c.omegaP = Zero;
    }
    updateGhosts();
    contactForces();
}


// ************************************************************************* //
