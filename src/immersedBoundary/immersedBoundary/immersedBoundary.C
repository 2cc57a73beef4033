#include "immersedBoundary.H"
#include "checkedInput.H"
#include "lowStorageRK3.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedBoundary, 0);
}

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::readDict(const wordList& otherKeywords)
{
    wordList keywords
    ({
        "active", "cloud", "kernel", "nPasses", "retraction"
    });
    keywords.append(otherKeywords);
    checkedInput::checkKeywords(dict_, keywords);
    active_ = checkedInput::getSwitch(dict_, "active");
    cloudName_ = dict_.getOrDefault<word>("cloud", "particles");
    kernel_ = deltaKernel::New(dict_);
    nPasses_ = checkedInput::getOrDefault<label>(dict_, "nPasses", 2, 1, 20);
    retraction_ =
        checkedInput::getOrDefault<scalar>(dict_, "retraction", 0.3, 0, 0.5);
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


void Foam::immersedBoundary::setProcs(body& b) const
{
    labelVector lo, hi;
    supportRange(b, lo, hi);
    DynamicList<label> procs;
    forAll(procBoxes_.boxes(), proci)
    {
        if (proci == b.owner || procBoxes_.meets(lo, hi, proci))
        {
            procs.append(proci);
        }
    }
    b.procs.transfer(procs);
    b.offset.setSize(b.procs.size(), -1);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary
(
    const fvMesh& mesh,
    const wordList& otherKeywords
)
:
    mesh_(mesh),
    grid_(cartesianGrid::New(mesh)),
    procBoxes_(processorBoxes::New(mesh)),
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
    readDict(otherKeywords);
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
    if (!cloud.holdAll() && !cloud.prescribed())
    {
        forAll(cloud.fixed(), i)
        {
            nFree += !cloud.fixed()[i];
        }
    }
    perStage_ = returnReduce(nFree, sumOp<label>()) > 0;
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


void Foam::immersedBoundary::beginStage(demCloud& cloud, const scalar dt)
{
    clockTime clock;
    dt_ = dt;
    takeBodies(cloud);
    wallTime_[0] += clock.elapsedTime();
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
