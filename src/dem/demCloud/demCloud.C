/*---------------------------------------------------------------------------*\
    demCloud: soft-sphere DEM, construction and time integration
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demInput.H"
#include "initialParticles.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::demCloud::readDict()
{
    demInput::checkKeywords
    (
        dict_,
        {
            "rhoP", "rhoF", "g", "buoyancy", "nSubSteps",
            "substepsPerContact", "holdAll", "contactModel",
            contactModel::modelType(dict_) + "Coeffs",
            "initialParticles", "settle"
        }
    );
    const scalar inf = demInput::inf;
    rhoP_ = demInput::get<scalar>(dict_, "rhoP", 0, inf, true);
    rhoF_ = demInput::get<scalar>(dict_, "rhoF", 0, inf);
    if (!dict_.found("g", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'g' (gravity vector [m/s^2], e.g. (0 -9.81 0)) is"
            << " missing in dictionary " << dict_.name() << exit(FatalIOError);
    }
    g_ = dict_.get<vector>("g");
    buoyancy_ = demInput::getSwitch(dict_, "buoyancy");
    holdAll_ = demInput::getSwitchOrDefault(dict_, "holdAll", false);
    substepsPerContact_ =
        demInput::getOrDefault<scalar>(dict_, "substepsPerContact", 10, 1, inf);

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
    dampN_.setSize(mine.size(), Zero);
    dampT_.setSize(mine.size(), Zero);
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
    skin_ = 0.1*dMax;
    cutoff_ = dMax + contact_->range() + skin_;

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


void Foam::demCloud::subset(const labelUList& keep)
{
    id_ = labelList(UIndirectList<label>(id_, keep));
    d_ = scalarField(d_, keep);
    x_ = vectorField(x_, keep);
    U_ = vectorField(U_, keep);
    omega_ = vectorField(omega_, keep);
    fixed_ = boolList(UIndirectList<bool>(fixed_, keep));
    fExt_ = vectorField(fExt_, keep);
    tExt_ = vectorField(tExt_, keep);
    fc_ = vectorField(fc_, keep);
    tc_ = vectorField(tc_, keep);
    dampN_ = scalarField(dampN_, keep);
    dampT_ = scalarField(dampT_, keep);
    Up_ = vectorField(Up_, keep);
    omegaP_ = vectorField(omegaP_, keep);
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
    const List<cartesianGrid::box>& boxes = grid_.procBoxes();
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


void Foam::demCloud::kickDrift(const scalar dt)
{
    forAll(x_, i)
    {
        if (fixed_[i])
        {
            Up_[i] = Zero;
            omegaP_[i] = Zero;
            continue;
        }
        const vector a((fc_[i] + fExt_[i] + weight(i))/mass(i));
        const vector alpha((tc_[i] + tExt_[i])/inertia(i));
        U_[i] += 0.5*dt*a;
        omega_[i] += 0.5*dt*alpha;
        x_[i] += dt*U_[i];
        Up_[i] = U_[i] + 0.5*dt*a;
        omegaP_[i] = omega_[i] + 0.5*dt*alpha;
    }
}


void Foam::demCloud::kick(const scalar dt)
{
    forAll(x_, i)
    {
        if (!fixed_[i])
        {
            U_[i] += (0.5*dt/mass(i))*(fc_[i] + fExt_[i] + weight(i));
            omega_[i] += (0.5*dt/inertia(i))*(tc_[i] + tExt_[i]);
        }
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
    nSubSteps_(0),
    substepsPerContact_(10),
    lo_(grid_.origin()),
    hi_(grid_.origin() + cmptMultiply(grid_.spacing(), vector(grid_.nCells()))),
    skin_(0),
    cutoff_(0),
    contactForcesRead_(false),
    nContacts_(0),
    maxOverlap_(0),
    elasticEnergy_(0)
{
    readDict();

    const List<cartesianGrid::box>& boxes = grid_.procBoxes();
    boxLo_.setSize(boxes.size());
    boxHi_.setSize(boxes.size());
    forAll(boxes, proci)
    {
        boxLo_[proci] = lo_ + cmptMultiply(grid_.spacing(), vector(boxes[proci].start));
        boxHi_[proci] =
            boxLo_[proci] + cmptMultiply(grid_.spacing(), vector(boxes[proci].size));
    }
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = grid_.periodic(d);
    }

    const bool restart = readState();
    if (!restart)
    {
        createParticles();
    }
    fExt_.setSize(size(), Zero);
    tExt_.setSize(size(), Zero);
    Up_ = U_;
    omegaP_ = omega_;

    const label me = Pstream::myProcNo();
    cells_.reset
    (
        new linkedCells(boxLo_[me], boxHi_[me], cutoff_, FixedList<bool, 3>(false))
    );

    rebuild();
    if (!restart || !contactForcesRead_)
    {
        contactForces(0);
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
    Info<< (holdAll_ ? "; all particles held fixed" : "") << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


void Foam::demCloud::evolve(const scalar deltaT, const label nSub)
{
    if (!holdAll_)
    {
        const scalar dt = deltaT/nSub;
        for (label s = 0; s < nSub; ++s)
        {
            kickDrift(dt);
            if (listsValid())
            {
                updateGhosts();
            }
            else
            {
                rebuild();
            }
            contactForces(dt);
            kick(dt);
        }
        rebuild();
    }
    report(holdAll_ ? 0 : nSub);
}


void Foam::demCloud::stop()
{
    U_ = Zero;
    omega_ = Zero;
    Up_ = Zero;
    omegaP_ = Zero;
    updateGhosts();
    contactForces(0);
}


// ************************************************************************* //
