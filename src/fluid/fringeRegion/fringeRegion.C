// SPDX-License-Identifier: GPL-3.0-or-later
#include "fringeRegion.H"
#include "volFields.H"
#include "checkedInput.H"
#include "cartesianGrid.H"
#include "runGuard.H"
#include "OStringStream.H"
#include "messagePrecision.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fringeRegion::fringeRegion(const fvMesh& mesh)
:
    dict_
    (
        IOobject
        (
            "fringeProperties",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    ),
    active_(false),
    U_(Zero),
    dir_(0),
    start_(0),
    length_(0),
    x0_(0),
    L_(0),
    h_(0)
{
    if (!checkedInput::present(dict_))
    {
        return;
    }
    checkedInput::checkKeywords
    (
        dict_, {"active", "direction", "start", "length", "rampLength", "U"}
    );
    active_ = checkedInput::getSwitch(dict_, "active");
    if (!active_)
    {
        return;
    }
    const cartesianGrid& grid = cartesianGrid::New(mesh);
    const label d = checkedInput::get<label>(dict_, "direction", 0, 2);
    const scalar L = grid.nCells()[d]*grid.spacing()[d];
    const scalar x0 = grid.origin()[d];
    const scalar start = checkedInput::get<scalar>(dict_, "start", x0, x0 + L);
    const scalar length = checkedInput::get<scalar>(dict_, "length", 0, L, true, true);
    const scalar ramp =
        checkedInput::get<scalar>(dict_, "rampLength", 0, 0.5*length, true);
    if (!dict_.found("U", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'U' (a vector) is missing in dictionary "
            << dict_.name() << exit(FatalIOError);
    }
    U_ = dict_.get<vector>("U");
    dir_ = d;
    start_ = start;
    length_ = length;
    x0_ = x0;
    L_ = L;
    h_ = grid.spacing()[d];

    // s(r) = 3 r^2 - 2 r^3 on the ramps, 1 between; periodic in x_d
    auto smooth = [](const scalar r)
    {
        const scalar c = min(max(r, scalar(0)), scalar(1));
        return c*c*(3 - 2*c);
    };
    DynamicList<label> cells;
    DynamicList<scalar> weights;
    const vectorField& C = mesh.C().primitiveField();
    forAll(C, celli)
    {
        scalar x = C[celli][d] - start;
        x -= L*std::floor(x/L);
        const scalar s = x < length ? min(smooth(x/ramp), smooth((length - x)/ramp)) : 0;
        if (s > 0)
        {
            cells.append(celli);
            weights.append(s);
        }
    }
    cells_.transfer(cells);
    weight_.transfer(weights);
    Info<< "Fringe region: " << returnReduce(cells_.size(), sumOp<label>())
        << " cells from " << start << " over " << length << " along axis " << d
        << ", driven to " << U_ << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fringeRegion::clear(vectorField& f) const
{
    for (const label c : cells_)
    {
        f[c] = Zero;
    }
}


void Foam::fringeRegion::addForcing
(
    const vectorField& uTilde,
    vectorField& f,
    const scalar dt
) const
{
    forAll(cells_, i)
    {
        const label c = cells_[i];
        f[c] += weight_[i]*(U_ - uTilde[c])/dt;
    }
}


void Foam::fringeRegion::checkParticles
(
    const vectorField& x,
    const scalarField& d,
    const labelUList& id,
    const scalar halfWidth,
    const word& kernel
) const
{
    if (!active_)
    {
        return;
    }
    const messagePrecision messages;    // the texts built here print as Info
    OStringStream found;
    bool bad = false;
    forAll(x, i)
    {
        // The centre from the slab's start, in [0, L); the support reaches
        // the slab or its periodic image at L
        const scalar reach = 0.5*d[i] + halfWidth*h_;
        scalar s = x[i][dir_] - start_;
        s -= L_*std::floor(s/L_);
        if (!(s - reach >= length_ && s + reach <= L_))
        {
            bad = true;
            found<< "    particle index " << i << " id " << id[i] << " at "
                << x[i] << " d " << d[i] << ": its support reaches "
                << x[i][dir_] - reach << " to " << x[i][dir_] + reach << nl;
        }
    }
    OStringStream head;
    head<< "At time " << dict_.time().timeName() << " the kernel support of a"
        << " sphere (its radius + " << halfWidth << " h of the " << kernel
        << " kernel, h = " << h_ << ") reaches the fringe region, the slab"
        << " of axis " << dir_ << " from " << start_ << " to "
        << start_ + length_ << " (periodic over " << x0_ << " to " << x0_ + L_
        << ", constant/" << dict_.name() << "):";
    runGuard::stop
    (
        bad, head.str(), found.str(),
        "The fringe would force the fluid at the sphere's markers. Move the"
        " fringe (start, length) away from the spheres' path, or enlarge the"
        " box in the fringe's direction."
    );
}


// ************************************************************************* //
