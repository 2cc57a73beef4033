#include "immersedBoundary.H"
#include "checkedInput.H"
#include "lowStorageRK3.H"
#include "clockTime.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedBoundary, 0);
}

const Foam::scalar Foam::immersedBoundary::minDensityRatio = 0.3;
const Foam::scalar Foam::immersedBoundary::minRigidRatio = 1.2;

namespace
{
    //- The treatments of the fluid inside free spheres
    const Foam::Enum<int> innerFluidNames({{0, "integral"}, {1, "rigid"}});
}

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::readDict()
{
    checkedInput::checkKeywords
    (
        dict_,
        {
            "active", "cloud", "kernel", "nPasses", "retraction",
            "volumeSamples", "virtualMass", "innerFluid"
        }
    );
    active_ = checkedInput::getSwitch(dict_, "active");
    cloudName_ = dict_.getOrDefault<word>("cloud", "particles");
    kernel_ = deltaKernel::New(dict_);
    nPasses_ = checkedInput::getOrDefault<label>(dict_, "nPasses", 2, 1, 20);
    retraction_ =
        checkedInput::getOrDefault<scalar>(dict_, "retraction", 0.3, 0, 0.5);
    volumeSamples_ =
        checkedInput::getOrDefault<label>(dict_, "volumeSamples", 4, 1, 16);
    virtualMass_ =
        checkedInput::getOrDefault<scalar>(dict_, "virtualMass", 1, 0, 4);
    rigidInner_ =
        dict_.found("innerFluid", keyType::LITERAL)
     && checkedInput::getEnum(dict_, "innerFluid", innerFluidNames) == 1;
}


Foam::label Foam::immersedBoundary::shapeOf(const scalar d)
{
    forAll(shapeD_, i)
    {
        if (shapeD_[i] == d)
        {
            return i;
        }
    }
    const scalar R = 0.5*d - retraction_*h_;
    if (R <= 0)
    {
        FatalErrorInFunction
            << "A sphere of diameter " << d << " is smaller than the "
            << "retraction (" << retraction_ << " of the spacing " << h_
            << ", keyword 'retraction' in " << dict_.name() << ")"
            << exit(FatalError);
    }
    shapeD_.append(d);
    shapes_.append(new sphereMarkers(R, h_));
    return shapeD_.size() - 1;
}


Foam::scalar Foam::immersedBoundary::supportReach(const body& b) const
{
    return shapes_[b.shape].radius() + mag(b.U)*dt_ + kernel_->halfWidth()*h_;
}


void Foam::immersedBoundary::supportRange
(
    const body& b,
    labelVector& lo,
    labelVector& hi
) const
{
    const scalar reach = supportReach(b);
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (b.x[d] - grid_.origin()[d])/h_ - 0.5;
        lo[d] = label(std::floor(s - reach/h_)) + 1;
        hi[d] = label(std::floor(s + reach/h_));
        if (!grid_.periodic(d))
        {
            lo[d] = max(lo[d], label(0));
            hi[d] = min(hi[d], grid_.nCells()[d] - 1);
        }
    }
}


bool Foam::immersedBoundary::meets
(
    const labelVector& lo,
    const labelVector& hi,
    const cartesianGrid::box& bx
) const
{
    for (direction d = 0; d < 3; ++d)
    {
        const label n = grid_.nCells()[d];
        const label a = bx.start[d], b = bx.start[d] + bx.size[d] - 1;
        bool any = false;
        if (grid_.periodic(d))
        {
            if (hi[d] - lo[d] + 1 >= n)
            {
                continue;
            }
            for (label shift = -n; shift <= n; shift += n)
            {
                any = any || (lo[d] + shift <= b && hi[d] + shift >= a);
            }
        }
        else
        {
            any = lo[d] <= b && hi[d] >= a;
        }
        if (!any)
        {
            return false;
        }
    }
    return true;
}


void Foam::immersedBoundary::setProcs(body& b) const
{
    labelVector lo, hi;
    supportRange(b, lo, hi);
    DynamicList<label> procs;
    forAll(grid_.procBoxes(), proci)
    {
        if (proci == b.owner || meets(lo, hi, grid_.procBoxes()[proci]))
        {
            procs.append(proci);
        }
    }
    b.procs.transfer(procs);
    b.offset.setSize(b.procs.size(), -1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary(const fvMesh& mesh)
:
    mesh_(mesh),
    grid_(cartesianGrid::New(mesh)),
    dict_
    (
        IOobject
        (
            "immersedBoundaryProperties",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    ),
    active_(false),
    cloudName_("particles"),
    nPasses_(0),
    retraction_(0),
    volumeSamples_(4),
    virtualMass_(1),
    rigidInner_(false),
    perStage_(false),
    h_(grid_.spacing().x()),
    rCellVolume_(1/cmptProduct(grid_.spacing())),
    direct_(true),
    markersPlaced_(false),
    still_(false),
    dt_(0),
    requests_(-1),
    nSharedMarkers_(0),
    residualMax_(0),
    residualRms_(0),
    nMarkersOwned_(0),
    wallTime_(Zero),
    waitTime_(0),
    markerPasses_(0)
{
    if (!checkedInput::present(dict_))
    {
        return;
    }
    readDict();
    if (!active_)
    {
        return;
    }

    const vector& h = grid_.spacing();
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.empty(d) || mag(h[d] - h_) > 1e-6*h_)
        {
            FatalErrorInFunction
                << "The immersed boundaries (" << dict_.name() << ") need"
                << " a three-dimensional grid of cubic cells; the spacing"
                << " is " << h << ": make the blockMesh cell counts give"
                << " equal spacings in x, y and z" << exit(FatalError);
        }
    }

    const cartesianGrid::box& bx = grid_.localBox();
    cellOfBox_.setSize(cmptProduct(bx.size));
    forAll(cellOfBox_, n)
    {
        const label nx = bx.size.x(), nxy = nx*bx.size.y();
        const labelVector ijk
        (
            bx.start.x() + n % nx,
            bx.start.y() + (n % nxy)/nx,
            bx.start.z() + n/nxy
        );
        cellOfBox_[n] = grid_.cellLabel(ijk);
        direct_ = direct_ && cellOfBox_[n] == n;
    }

    Info<< "Immersed boundaries: kernel " << kernel_->type()
        << ", " << nPasses_ << " forcing passes per stage, retraction "
        << retraction_ << " of the spacing, cloud " << cloudName_ << nl
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::attach(const demCloud& cloud)
{
    label nFree = 0;
    scalar dMin = GREAT;
    if (!cloud.holdAll() && !cloud.prescribed())
    {
        forAll(cloud.fixed(), i)
        {
            nFree += !cloud.fixed()[i];
            dMin = cloud.fixed()[i] ? dMin : min(dMin, cloud.d()[i]);
        }
    }
    reduce(nFree, sumOp<label>());
    reduce(dMin, minOp<scalar>());
    perStage_ = nFree > 0;
    if (!perStage_)
    {
        return;
    }
    const scalar ratio = cloud.rhoP()/max(cloud.rhoF(), VSMALL);
    if (rigidInner_ && ratio < minRigidRatio)
    {
        FatalErrorInFunction
            << setprecision(6) << "The density ratio rhoP/rhoF = " << ratio
            << " of the free particles of cloud " << cloud.name()
            << " (keywords rhoP and rhoF in constant/" << cloud.name()
            << "Properties) is below " << minRigidRatio << ", the lowest"
            << " at which 'innerFluid rigid' (" << dict_.name() << ") is"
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
    // Measured (tutorials/ibmDemFoam/TO1/README.md): a released bed at
    // D/h 5 diverges with virtual mass 1, not with 2 or 3; at D/h 10 1 holds
    if (!rigidInner_ && dMin/h_ < 8 && virtualMass_ < 2)
    {
        WarningInFunction
            << "Free spheres of " << dMin/h_ << " cells per diameter with "
            << "virtualMass " << virtualMass_ << " (" << dict_.name()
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
        Info<< "sampled at " << volumeSamples_ << "^2 chords per cell,"
            << " virtual mass " << virtualMass_ << nl << endl;
    }
}


void Foam::immersedBoundary::takeBodies(demCloud& cloud)
{
    const bool holdAll = cloud.holdAll();
    DynamicList<body> last;
    last.transfer(bodies_);
    forAll(cloud.x(), i)
    {
        const bool moves = !holdAll && !cloud.fixed()[i];
        body b;
        b.id = cloud.id()[i];
        b.owner = Pstream::myProcNo();
        b.local = i;
        b.d = cloud.d()[i];
        b.x = cloud.x()[i];
        b.U = moves ? cloud.U()[i] : Zero;
        b.omega = moves ? cloud.omega()[i] : Zero;
        b.free = moves && !cloud.prescribed();
        b.shape = shapeOf(b.d);
        b.start = 0;
        b.key = 0;
        b.nMarkers = shapes_[b.shape].size();
        bodies_.append(b);
    }
    distribute(cloud);

    // Markers of the bodies in order; the same spheres all at rest as at
    // the last placement keep their markers
    label start = 0;
    bool same = markersPlaced_ && last.size() == bodies_.size();
    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        b.start = start;
        start += b.nMarkers;
        same = same && b.U == vector::zero && b.omega == vector::zero
            && b.id == last[bi].id && b.x == last[bi].x && b.d == last[bi].d;
    }
    still_ = same;
    nSharedMarkers_ = 0;
    for (const body& b : bodies_)
    {
        nSharedMarkers_ += b.procs.size() > 1 ? b.nMarkers : 0;
    }
    markersPlaced_ = markersPlaced_ && still_;
    setExchange();

    force_.setSize(cloud.size());
    torque_.setSize(cloud.size());
    force_ = Zero;
    torque_ = Zero;
}


void Foam::immersedBoundary::beginStep(demCloud& cloud, const scalar dt)
{
    clockTime clock;
    dt_ = dt;

    // A cloud held still keeps its spheres, their order and their owners:
    // the spheres of the last step serve again (no exchange)
    if (cloud.holdAll() && markersPlaced_ && force_.size() == cloud.size())
    {
        still_ = true;
        force_ = Zero;
        torque_ = Zero;
    }
    else
    {
        takeBodies(cloud);
    }
    wallTime_[0] += clock.elapsedTime();
}


void Foam::immersedBoundary::beginStage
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
    dt_ = dt;
    takeBodies(cloud);
    wallTime_[0] += clock.timeIncrement();
    if (!rigidInner_ && !innerFromLastStage(stage))
    {
        findInnerCells(0);
        innerMoments(u, innerP0_, innerL0_);
    }
    innerEnd_.clear();
    wallTime_[3] += clock.timeIncrement();
}


bool Foam::immersedBoundary::innerFromLastStage(const label stage)
{
    // Within a step the last stage's end, over the volume the sphere was
    // predicted to take, is this stage's start: the stages' integrals then
    // add up to the step's.  A body new here had none of that volume in
    // this processor's cells (it lies within the kernels' reach of the
    // last stage): zero, as the sum over the processors needs.  Each step
    // starts afresh, as a restart does
    if (stage == 0)
    {
        return false;
    }
    innerP0_.setSize(bodies_.size());
    innerL0_.setSize(bodies_.size());
    forAll(bodies_, bi)
    {
        const auto iter = innerEnd_.cfind(bodies_[bi].id);
        innerP0_[bi] = iter.found() ? iter().first() : Zero;
        innerL0_[bi] = iter.found() ? iter().second() : Zero;
    }
    return true;
}


void Foam::immersedBoundary::endStage
(
    demCloud& cloud,
    const vectorField& u,
    const label stage,
    const scalar dt
)
{
    clockTime clock;
    List<vector> P(bodies_.size(), Zero), L(bodies_.size(), Zero);
    const scalar dtk = 2*lowStorageRK3::alpha[stage]*dt;
    if (!rigidInner_)
    {
        // d/dt of the integral over the moving volume: at the stage's end
        // over the body advanced by U dt_k.  Over the cells of its start
        // (a fixed volume) the surface's flux u (U.n) is lost: a sphere
        // carried at 4 u_g by a stream then settled 50% too slowly
        findInnerCells(dtk);
        innerMoments(u, P, L);
        forAll(P, bi)
        {
            innerEnd_.set(bodies_[bi].id, Pair<vector>(P[bi], L[bi]));
            P[bi] -= innerP0_[bi];
            L[bi] -= innerL0_[bi];
        }
        sumShared(P, L);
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
    vectorField& fExt = cloud.externalForce();
    vectorField& tExt = cloud.externalTorque();
    forAll(bodies_, bi)
    {
        const body& b = bodies_[bi];
        const label i = b.local;
        if (i < 0 || !b.free)
        {
            continue;
        }
        const vector J(rhoF*(dt*force_[i] + P[bi]));
        const vector H(rhoF*(dt*torque_[i] + L[bi]));
        const scalar m = cloud.mass(i), I = cloud.inertia(i);
        const scalar C = massRatio*m, Cr = massRatio*I;
        const scalar mf = rigidInner_ ? rhoF/cloud.rhoP()*m : 0;
        const scalar If = rigidInner_ ? rhoF/cloud.rhoP()*I : 0;
        const vector dU(cloud.U()[i] - cloud.Uold()[i]);
        const vector dOmega(cloud.omega()[i] - cloud.omegaOld()[i]);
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
    wallTime_[3] += clock.elapsedTime();
}


void Foam::immersedBoundary::correct
(
    const vectorField& uTilde,
    vectorField& f,
    const label stage,
    const scalar dt
)
{
    clockTime clock;
    // Given motion: the markers at the stage's end time; free spheres:
    // where the last stage left them
    scalar tau = 0;
    for (label k = 0; k <= stage && !perStage_; ++k)
    {
        tau += 2*lowStorageRK3::alpha[k]*dt;
    }
    // f is non-zero only where the last placement's kernels reach; zeroing
    // all of it (a memset) costs less than finding those cells at every
    // placement of moving markers (a sixth of the forcing's time)
    f = Zero;
    placeMarkers(tau);
    F_ = Zero;
    wallTime_[0] += clock.timeIncrement();

    // The predictor with the forcing so far is u~ + dt f: its
    // interpolation is that of u~ (once) plus dt that of f (linear)
    interpolateAll(uTilde);
    U0_ = Ui_;
    vectorField dF(X_.size());
    for (label pass = 0; pass < nPasses_; ++pass)
    {
        if (pass > 0)
        {
            interpolateAll(f);
        }
        forAll(dF, l)
        {
            const vector U(pass > 0 ? U0_[l] + dt*Ui_[l] : U0_[l]);
            dF[l] = (Ud_[l] - U)/dt;
        }
        F_ += dF;
        wallTime_[1] += clock.timeIncrement();
        spreadAll(dF, f);
        wallTime_[2] += clock.timeIncrement();
    }
    markerPasses_ += scalar(nPasses_)*X_.size();

    // Force and torque of the owned spheres: each stage's forcing enters
    // the momentum with the whole dt (Uhlmann 2005), so the step's force is
    // the sum over the stages (free spheres: beginStage resets it)
    for (const body& b : bodies_)
    {
        if (b.local < 0)
        {
            continue;
        }
        const point xc = b.x + tau*b.U;
        vector Fb(Zero), Tb(Zero);
        for (label l = b.start; l < b.start + b.nMarkers; ++l)
        {
            Fb += dV_[l]*F_[l];
            Tb += dV_[l]*((X_[l] - xc) ^ F_[l]);
        }
        force_[b.local] -= Fb;
        torque_[b.local] -= Tb;
    }

    if (stage == lowStorageRK3::nStages - 1)
    {
        interpolateAll(f);
        forAll(Ui_, l)
        {
            Ui_[l] = U0_[l] + dt*Ui_[l];
        }
        residual();
        wallTime_[1] += clock.timeIncrement();
    }
}


void Foam::immersedBoundary::endStep(demCloud& cloud) const
{
    const scalar rhoF = cloud.rhoF();
    cloud.externalForce() = rhoF*force_;
    cloud.externalTorque() = rhoF*torque_;
}


Foam::tmp<Foam::vectorField> Foam::immersedBoundary::interpolateMarkers
(
    const vectorField& u
)
{
    interpolateAll(u);
    return tmp<vectorField>::New(Ui_);
}


Foam::tmp<Foam::vectorField> Foam::immersedBoundary::spreadMarkers
(
    const vectorField& F
) const
{
    auto tf = tmp<vectorField>::New(mesh_.nCells(), Zero);
    spreadAll(F, tf.ref());
    return tf;
}


// ************************************************************************* //
