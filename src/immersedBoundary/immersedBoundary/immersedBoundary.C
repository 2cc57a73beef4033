// SPDX-License-Identifier: GPL-3.0-or-later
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary
(
    const fvMesh& mesh,
    const wordList& otherKeywords
)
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
    perStage_(false),
    h_(grid_.spacing().x()),
    markersPlaced_(false),
    still_(false),
    bodies_(mesh),
    dt_(0),
    markers_(mesh),
    residualMax_(0),
    residualRms_(0),
    residualLocalMax_(0),
    residualId_(-1),
    residualX_(Zero),
    nMarkersOwned_(0),
    wallTime_(Zero),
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
    bodies_.setForcing(retraction_, kernel_->halfWidth(), dict_.name());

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

    markers_.setKernel(*kernel_);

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
        const boolList& fixed = cloud.particles().fixed();
        forAll(fixed, i)
        {
            nFree += !fixed[i];
        }
    }
    perStage_ = returnReduce(nFree, sumOp<label>()) > 0;
}


void Foam::immersedBoundary::placeMarkers(const scalar tau)
{
    // Spheres at rest keep their markers from stage to stage
    if (markersPlaced_ && still_)
    {
        return;
    }
    markersPlaced_ = true;
    markers_.place(bodies_, tau);
    F_.setSize(markers_.size());
    U0_.setSize(markers_.size());
}


void Foam::immersedBoundary::residual()
{
    const DynamicField<vector>& Ud = markers_.Ud();
    const DynamicField<vector>& Ui = markers_.Ui();
    scalar maxErr = 0, sum2 = 0;
    label n = 0;
    residualId_ = -1;
    for (const body& b : bodies_)
    {
        if (b.local < 0)
        {
            continue;
        }
        for (label l = b.start; l < b.start + b.nMarkers; ++l)
        {
            const scalar e = mag(Ud[l] - Ui[l]);
            if (e > maxErr)
            {
                residualId_ = b.id;
                residualX_ = b.x;
            }
            maxErr = max(maxErr, e);
            sum2 += e*e;
        }
        n += b.nMarkers;
    }
    residualLocalMax_ = maxErr;
    reduce(maxErr, maxOp<scalar>());
    reduce(sum2, sumOp<scalar>());
    reduce(n, sumOp<label>());
    residualMax_ = maxErr;
    residualRms_ = n ? std::sqrt(sum2/n) : 0;
    nMarkersOwned_ = n;
}


void Foam::immersedBoundary::takeBodies(demCloud& cloud)
{
    // The same spheres all at rest as at the last placement keep their
    // markers
    const bool unchanged = bodies_.take(cloud, dt_);
    still_ = markersPlaced_ && unchanged;
    markersPlaced_ = markersPlaced_ && still_;

    force_.setSize(cloud.particles().size());
    torque_.setSize(cloud.particles().size());
    force_ = Zero;
    torque_ = Zero;
}


void Foam::immersedBoundary::beginStep(demCloud& cloud, const scalar dt)
{
    clockTime clock;
    dt_ = dt;

    // A cloud held still keeps its spheres, their order and their owners:
    // the spheres of the last step serve again (no exchange)
    if (cloud.holdAll() && markersPlaced_ && force_.size() == cloud.particles().size())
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
    const DynamicField<vector>& X = markers_.X();
    const DynamicField<vector>& Ud = markers_.Ud();
    const DynamicField<scalar>& dV = markers_.dV();
    DynamicField<vector>& Ui = markers_.Ui();
    markers_.interpolate(uTilde, bodies_);
    U0_ = Ui;
    vectorField dF(X.size());
    for (label pass = 0; pass < nPasses_; ++pass)
    {
        if (pass > 0)
        {
            markers_.interpolate(f, bodies_);
        }
        forAll(dF, l)
        {
            const vector U(pass > 0 ? U0_[l] + dt*Ui[l] : U0_[l]);
            dF[l] = (Ud[l] - U)/dt;
        }
        F_ += dF;
        wallTime_[1] += clock.timeIncrement();
        markers_.spread(dF, f);
        wallTime_[2] += clock.timeIncrement();
    }
    markerPasses_ += scalar(nPasses_)*X.size();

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
            Fb += dV[l]*F_[l];
            Tb += dV[l]*((X[l] - xc) ^ F_[l]);
        }
        force_[b.local] -= Fb;
        torque_[b.local] -= Tb;
    }

    if (stage == lowStorageRK3::nStages - 1)
    {
        markers_.interpolate(f, bodies_);
        forAll(Ui, l)
        {
            Ui[l] = U0_[l] + dt*Ui[l];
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
    markers_.interpolate(u, bodies_);
    return tmp<vectorField>::New(markers_.Ui());
}


Foam::tmp<Foam::vectorField> Foam::immersedBoundary::spreadMarkers
(
    const vectorField& F
) const
{
    auto tf = tmp<vectorField>::New(mesh_.nCells(), Zero);
    markers_.spread(F, tf.ref());
    return tf;
}


// ************************************************************************* //
