// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    particleFlux: volumetric particle flow rate per unit span
\*---------------------------------------------------------------------------*/

#include "particleFlux.H"
#include "particleState.H"
#include "checkedInput.H"
#include "functionObjectKeywords.H"
#include "mathematicalConstants.H"
#include "clockValue.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleFlux, 0);
    addToRunTimeSelectionTable(functionObject, particleFlux, dictionary);
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarField Foam::functionObjects::particleFlux::slabSums
(
    const cartesianGrid& grid,
    const vectorField& x,
    const scalarField& d,
    const vectorField& U,
    const direction dir
)
{
    const label n = grid.nCells()[dir];
    const scalar h = grid.spacing()[dir];
    const scalar x0 = grid.origin()[dir];
    const bool periodic = grid.periodic(dir);

    // Volume of a sphere of radius r (centre 0) in s' < s
    auto below = [](const scalar s, const scalar r)
    {
        const scalar c = max(-r, min(r, s));
        return constant::mathematical::pi*(r*r*(c + r) - (c*c*c + r*r*r)/3);
    };

    scalarField q(n, Zero);
    forAll(d, p)
    {
        const scalar r = 0.5*d[p];
        const scalar c = x[p][dir];
        const label i0 = label(std::floor((c - r - x0)/h));
        const label i1 = label(std::floor((c + r - x0)/h));
        for (label i = i0; i <= i1; ++i)
        {
            const label w = periodic ? (i % n + n) % n : i;
            if (w < 0 || w >= n)
            {
                continue;
            }
            const scalar a = x0 + i*h - c;
            q[w] += U[p].x()*(below(a + h, r) - below(a, r));
        }
    }
    return q;
}


Foam::scalarField Foam::functionObjects::particleFlux::profile
(
    const cartesianGrid& grid,
    const vectorField& x,
    const scalarField& d,
    const vectorField& U
)
{
    const vector L(cmptMultiply(grid.spacing(), vector(grid.nCells())));
    return slabSums(grid, x, d, U, 0)/(grid.spacing().x()*L.z());
}


Foam::scalarField Foam::functionObjects::particleFlux::density
(
    const cartesianGrid& grid,
    const vectorField& x,
    const scalarField& d,
    const vectorField& U
)
{
    const vector L(cmptMultiply(grid.spacing(), vector(grid.nCells())));
    return slabSums(grid, x, d, U, 1)/(L.x()*grid.spacing().y()*L.z());
}


void Foam::functionObjects::particleFlux::analyse()
{
    const scalar t = time_.value();
    const clockValue start(true);
    const particleState state(mesh_, cloudName_);
    const scalarField q(profile(grid_, state.x(), state.d(), state.U()));
    // Each file checked on its own, the record last: a run stopped between
    // two of the writes leaves no gap and no duplicate in any of them
    if (profileFile_->isNew(t))
    {
        profileFile_->write(t, q);
    }
    if (densityFile_->isNew(t))
    {
        densityFile_->write(t, density(grid_, state.x(), state.d(), state.U()));
    }
    if (fractionFile_->isNew(t))
    {
        const vectorField one(state.d().size(), vector(1, 0, 0));
        fractionFile_->write(t, density(grid_, state.x(), state.d(), one));
    }
    meanFile_->write(t, scalarList({average(q), min(q), max(q)}));
    Info<< type() << ' ' << name() << ": <q_p>_x " << average(q) << " ("
        << double(start.elapsed()) << " s)" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleFlux::particleFlux
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    bedFunctionObject(name, runTime, dict),
    grid_(cartesianGrid::New(mesh_))
{
    read(dict);
    // The cell centres along dir, for the headers
    auto centres = [this](const direction dir)
    {
        std::ostringstream os;
        for (label i = 0; i < grid_.nCells()[dir]; ++i)
        {
            os << ' ' << grid_.origin()[dir] + (i + 0.5)*grid_.spacing()[dir];
        }
        return os.str();
    };
    meanFile_.reset(new seriesFile(runTime, name, "flux",
        "time mean min max"));
    profileFile_.reset(new seriesFile(runTime, name, "fluxProfile",
        "time q_p at x =" + centres(0)));
    densityFile_.reset(new seriesFile(runTime, name, "fluxDensity",
        "time <phi_p u_p>_xz at y =" + centres(1)));
    fractionFile_.reset(new seriesFile(runTime, name, "solidFraction",
        "time <phi_p>_xz at y =" + centres(1)));
    start();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleFlux::read(const dictionary& dict)
{
    bedFunctionObject::read(dict);
    checkedInput::checkKeywords(dict, functionObjectKeywords({"cloud"}));
    cloudName_ = dict.getOrDefault<word>("cloud", "particles");
    return true;
}



// ************************************************************************* //
