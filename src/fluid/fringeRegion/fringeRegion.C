// SPDX-License-Identifier: GPL-3.0-or-later
#include "fringeRegion.H"
#include "volFields.H"
#include "checkedInput.H"
#include "cartesianGrid.H"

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
    U_(Zero)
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


// ************************************************************************* //
