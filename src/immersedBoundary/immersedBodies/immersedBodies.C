// SPDX-License-Identifier: GPL-3.0-or-later
#include "immersedBodies.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::immersedBodies::shapeOf(const scalar d)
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
            << ", keyword 'retraction' in " << dictName_ << ")"
            << exit(FatalError);
    }
    shapeD_.append(d);
    shapes_.append(new sphereMarkers(R, h_));
    return shapeD_.size() - 1;
}


Foam::scalar Foam::immersedBodies::supportReach(const body& b) const
{
    return shapes_[b.shape].radius() + mag(b.U)*dt_ + halfWidth_*h_;
}


void Foam::immersedBodies::supportRange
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


void Foam::immersedBodies::setProcs(body& b) const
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

Foam::immersedBodies::immersedBodies(const fvMesh& mesh)
:
    grid_(cartesianGrid::New(mesh)),
    procBoxes_(processorBoxes::New(mesh)),
    h_(grid_.spacing().x()),
    retraction_(0),
    halfWidth_(0),
    dt_(0),
    nSharedMarkers_(0),
    requests_(-1),
    waitTime_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBodies::setForcing
(
    const scalar retraction,
    const scalar halfWidth,
    const fileName& dictName
)
{
    retraction_ = retraction;
    halfWidth_ = halfWidth;
    dictName_ = dictName;
}


bool Foam::immersedBodies::take(demCloud& cloud, const scalar dt)
{
    dt_ = dt;
    const bool holdAll = cloud.holdAll();
    DynamicList<body> last;
    last.transfer(bodies_);
    const demParticles& p = cloud.particles();
    forAll(p.x(), i)
    {
        const bool moves = !holdAll && !p.fixed()[i];
        body b;
        b.id = p.id()[i];
        b.owner = Pstream::myProcNo();
        b.local = i;
        b.d = p.d()[i];
        b.x = p.x()[i];
        b.U = moves ? p.U()[i] : Zero;
        b.omega = moves ? p.omega()[i] : Zero;
        b.free = moves && !cloud.prescribed();
        b.shape = shapeOf(b.d);
        b.start = 0;
        b.key = 0;
        b.nMarkers = shapes_[b.shape].size();
        bodies_.append(b);
    }
    distribute(cloud);

    // Markers of the bodies in order; are they the same spheres, all at
    // rest, as the last time?
    label start = 0;
    bool same = last.size() == bodies_.size();
    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        b.start = start;
        start += b.nMarkers;
        same = same && b.U == vector::zero && b.omega == vector::zero
            && b.id == last[bi].id && b.x == last[bi].x && b.d == last[bi].d;
    }
    nSharedMarkers_ = 0;
    for (const body& b : bodies_)
    {
        nSharedMarkers_ += b.procs.size() > 1 ? b.nMarkers : 0;
    }
    setExchange();
    return same;
}


// ************************************************************************* //
