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

Foam::scalarField Foam::functionObjects::particleFlux::profile
(
    const cartesianGrid& grid,
    const vectorField& x,
    const scalarField& d,
    const vectorField& U
)
{
    const label nx = grid.nCells().x();
    const scalar dx = grid.spacing().x();
    const scalar x0 = grid.origin().x();
    const scalar Lz = grid.spacing().z()*grid.nCells().z();
    const bool periodic = grid.periodic(0);

    // Volume of a sphere of radius r (centre 0) in x < s
    auto below = [](const scalar s, const scalar r)
    {
        const scalar c = max(-r, min(r, s));
        return constant::mathematical::pi*(r*r*(c + r) - (c*c*c + r*r*r)/3);
    };

    scalarField q(nx, Zero);
    forAll(d, p)
    {
        const scalar r = 0.5*d[p];
        const label i0 = label(std::floor((x[p].x() - r - x0)/dx));
        const label i1 = label(std::floor((x[p].x() + r - x0)/dx));
        for (label i = i0; i <= i1; ++i)
        {
            const label w = periodic ? (i % nx + nx) % nx : i;
            if (w < 0 || w >= nx)
            {
                continue;
            }
            const scalar a = x0 + i*dx - x[p].x();
            q[w] += U[p].x()*(below(a + dx, r) - below(a, r));
        }
    }
    return q/(dx*Lz);
}


void Foam::functionObjects::particleFlux::analyse()
{
    const scalar t = time_.value();
    const clockValue start(true);
    const particleState state(mesh_, cloudName_);
    const scalarField q(profile(grid_, state.x(), state.d(), state.U()));
    meanFile_->write(t, scalarList({average(q), min(q), max(q)}));
    profileFile_->write(t, q);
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
    std::ostringstream xs;
    for (label i = 0; i < grid_.nCells().x(); ++i)
    {
        xs << ' ' << grid_.origin().x() + (i + 0.5)*grid_.spacing().x();
    }
    meanFile_.reset(new seriesFile(runTime, name, "flux",
        "time mean min max"));
    profileFile_.reset(new seriesFile(runTime, name, "fluxProfile",
        "time q_p at x =" + xs.str()));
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
