// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    bedFlowParameters: u_b, Re_b, u_tau, Re_tau, Theta, Ga, H/D; the bed
    shear stress from the momentum balance and from the stress profile
\*---------------------------------------------------------------------------*/

#include "bedFlowParameters.H"
#include "checkedInput.H"
#include "functionObjectKeywords.H"
#include "IOdictionary.H"
#include "clockValue.H"
#include "emptyFvPatch.H"
#include "addToRunTimeSelectionTable.H"
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedFlowParameters, 0);
    addToRunTimeSelectionTable(functionObject, bedFlowParameters, dictionary);
}
}

const Foam::Enum<Foam::functionObjects::bedFlowParameters::channelType>
Foam::functionObjects::bedFlowParameters::channelTypeNames
({
    { channelType::closed, "closed" },
    { channelType::open, "open" }
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    IOdictionary constantDict(const fvMesh& mesh, const word& name)
    {
        return IOdictionary
        (
            IOobject
            (
                name,
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::bedFlowParameters::planeAverages
(
    const volVectorField& U,
    scalarField& u,
    scalarField& v,
    scalarField& uv
) const
{
    const cartesianGrid& grid = cartesianGrid::New(mesh_);
    const label ny = grid.nCells().y();
    u.setSize(ny, Zero);
    v.setSize(ny, Zero);
    uv.setSize(ny, Zero);
    forAll(U, celli)
    {
        const label j = grid.ijk(celli).y();
        u[j] += U[celli].x();
        v[j] += U[celli].y();
        uv[j] += U[celli].x()*U[celli].y();
    }
    reduce(u, sumOp<scalarField>());
    reduce(v, sumOp<scalarField>());
    reduce(uv, sumOp<scalarField>());
    const scalar n = grid.nCells().x()*grid.nCells().z();
    u /= n;
    v /= n;
    uv /= n;
}


bool Foam::functionObjects::bedFlowParameters::drivingGradient
(
    scalar& gradP
) const
{
    const IOdictionary state
    (
        IOobject
        (
            "drivingForceProperties",
            time_.timeName(),
            "uniform",
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!state.found("gradPStepAverage"))
    {
        WarningInFunction
            << "Function object " << name() << ": no keyword"
            << " 'gradPStepAverage' in " << state.objectPath()
            << " (ibmDemFoam writes it at each write time); the columns that"
            << " need the driving gradient (gradP, tau_b, u_tau, Re_tau,"
            << " Theta) are nan at time " << time_.timeName() << endl;
        return false;
    }
    gradP = state.get<vector>("gradPStepAverage").x();
    return true;
}


Foam::scalar Foam::functionObjects::bedFlowParameters::topStress
(
    const volVectorField& U
) const
{
    // The faces of the non-coupled patches whose outward normal is +y; the
    // wall-normal gradient as the solver's viscous flux takes it (zero in
    // the tangential components of a slip patch)
    scalar force = 0, area = 0;
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& pf = U.boundaryField()[patchi];
        if (pf.coupled() || isA<emptyFvPatch>(pf.patch()))
        {
            continue;
        }
        const vectorField& Sf = pf.patch().Sf();
        const scalarField& magSf = pf.patch().magSf();
        const vectorField snGrad(pf.snGrad());
        forAll(Sf, facei)
        {
            if (Sf[facei].y() > 0.5*magSf[facei])
            {
                force += nu_*snGrad[facei].x()*magSf[facei];
                area += magSf[facei];
            }
        }
    }
    reduce(force, sumOp<scalar>());
    reduce(area, sumOp<scalar>());
    if (area <= 0)
    {
        FatalErrorInFunction
            << "Function object " << name() << ": the mesh has no boundary"
            << " patch with outward normal +y (the channel's top wall or"
            << " free-slip surface) for the top stress of the momentum"
            << " balance" << exit(FatalError);
    }
    return -force/area;
}


void Foam::functionObjects::bedFlowParameters::analyse()
{
    const scalar t = time_.value();

    const clockValue start(true);
    const solidPhase& solid = solidPhase::New(mesh_);
    solid.update(cloudName_, threshold_);
    const particleState& state = solid.state();
    const scalar hb = average(solid.bedHeight());

    const cartesianGrid& grid = solid.grid();
    const scalar dy = grid.spacing().y();
    const scalar y0 = grid.origin().y();
    const label ny = grid.nCells().y();
    const scalar hf = y0 + ny*dy - hb;

    scalar D = D_;
    if (D <= 0)
    {
        if (state.size() == 0)
        {
            FatalErrorInFunction
                << "Function object " << name() << ": cloud " << cloudName_
                << " has no particles at time " << time_.timeName()
                << "; give the keyword 'D' (particle diameter, (0, inf))"
                << exit(FatalError);
        }
        D = average(state.d());
    }

    // U of the registry, or as written
    tmp<volVectorField> tU;
    if (foundObject<volVectorField>(UName_))
    {
        tU.cref(lookupObject<volVectorField>(UName_));
    }
    else
    {
        tU = tmp<volVectorField>::New
        (
            IOobject
            (
                UName_, time_.timeName(), mesh_, IOobject::MUST_READ,
                IOobject::NO_WRITE, false
            ),
            mesh_
        );
    }
    scalarField u, v, uv;
    planeAverages(tU(), u, v, uv);

    // The instantaneous total shear stress at the faces between layers,
    // fitted by a line and extrapolated to h_b (not clipped)
    const scalar lo = hb + fitLo_*hf;
    const scalar hi = hb + fitHi_*hf;
    scalar n = 0, sy = 0, st = 0, syy = 0, syt = 0;
    for (label j = 0; j < ny - 1; ++j)
    {
        const scalar y = y0 + (j + 1)*dy;
        if (y >= lo && y <= hi)
        {
            const scalar rs =
                0.5*(uv[j] - u[j]*v[j] + uv[j + 1] - u[j + 1]*v[j + 1]);
            const scalar tau = nu_*(u[j + 1] - u[j])/dy - rs;
            n += 1;
            sy += y;
            st += tau;
            syy += y*y;
            syt += y*tau;
        }
    }
    if (n < 2)
    {
        FatalErrorInFunction
            << "Function object " << name() << ": keyword 'fitRange' ("
            << fitLo_ << ' ' << fitHi_ << ") of the fluid height " << hf
            << " above the bed holds " << n << " cell faces at time "
            << time_.timeName() << "; it needs two or more" << exit(FatalError);
    }
    const scalar slope = (n*syt - sy*st)/(n*syy - sy*sy);
    const scalar tauFit = (st - slope*sy)/n + slope*hb;

    // The streamwise momentum balance of the fluid above h_b, stationary:
    // the driving force on the column less the stress at the top
    const scalar tauTop = topStress(tU());
    const scalar ug = std::sqrt((rhoP_/rhoF_ - 1)*mag(g_)*D);
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    scalar gradP = nan, tauB = nan, uTau = nan;
    if (drivingGradient(gradP))
    {
        tauB = gradP*hf - tauTop;
        uTau = (tauB < 0 ? -1 : 1)*std::sqrt(mag(tauB));
        if (!(tauB > 0))
        {
            WarningInFunction
                << "Function object " << name() << ": bed shear stress"
                << " tau_b = gradP h_f - tau_top = " << gradP << " * " << hf
                << " - " << tauTop << " = " << tauB << " at time "
                << time_.timeName() << " is not positive: the driving"
                << " gradient does not push the fluid above the bed"
                << " downstream; u_tau, Re_tau and Theta are written with"
                << " its sign" << endl;
        }
    }

    const scalar ub = sum(u)*dy/hf;
    const scalar H = channel_ == channelType::closed ? 0.5*hf : hf;

    file_->write(t, scalarList({hb, hf, ub, 2*H*ub/nu_, uTau, uTau*hf/nu_,
        tauB/sqr(ug), ug*D/nu_, H/D, gradP, tauTop, tauB, tauFit}));
    Info<< type() << ' ' << name() << ": u_b " << ub << " u_tau " << uTau
        << " Theta " << tauB/sqr(ug) << " (tau_b " << tauB << ", fitted "
        << tauFit << "; " << double(start.elapsed()) << " s)" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedFlowParameters::bedFlowParameters
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    bedFunctionObject(name, runTime, dict),
    threshold_(0.1),
    channel_(channelType::closed),
    fitLo_(0.2),
    fitHi_(0.8),
    D_(0),
    UName_("U"),
    nu_(0),
    rhoP_(0),
    rhoF_(0),
    g_(Zero)
{
    read(dict);
    file_.reset(new seriesFile(runTime, name, "flowParameters",
        "time h_b h_f u_b Re_b u_tau Re_tau Theta Ga H/D gradP tau_top tau_b"
        " tau_fit"));
    start();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bedFlowParameters::read(const dictionary& dict)
{
    bedFunctionObject::read(dict);
    checkedInput::checkKeywords
    (
        dict,
        functionObjectKeywords
        ({"cloud", "threshold", "channel", "fitRange", "D", "U"})
    );
    cloudName_ = dict.getOrDefault<word>("cloud", "particles");
    threshold_ = checkedInput::getOrDefault<scalar>
    (
        dict, "threshold", 0.1, 0, 1, true, true
    );
    channel_ = checkedInput::getEnum(dict, "channel", channelTypeNames);
    const Pair<scalar> range
    (
        dict.getOrDefault<Pair<scalar>>("fitRange", Pair<scalar>(0.2, 0.8))
    );
    checkedInput::checkRange<scalar>(dict, "fitRange (lo)", range.first(),
        0, 1);
    checkedInput::checkRange<scalar>(dict, "fitRange (hi)", range.second(),
        range.first(), 1, true);
    fitLo_ = range.first();
    fitHi_ = range.second();
    D_ = checkedInput::getOrDefault<scalar>(dict, "D", 0, 0, checkedInput::inf,
        true);
    UName_ = dict.getOrDefault<word>("U", "U");

    const IOdictionary transport(constantDict(mesh_, "transportProperties"));
    nu_ = dimensionedScalar("nu", dimViscosity, transport).value();
    const IOdictionary cloud(constantDict(mesh_, cloudName_ + "Properties"));
    rhoP_ = cloud.get<scalar>("rhoP");
    rhoF_ = cloud.get<scalar>("rhoF");
    g_ = cloud.get<vector>("g");
    if (!(rhoF_ > 0 && rhoP_ > rhoF_ && mag(g_) > 0))
    {
        FatalIOErrorInFunction(cloud)
            << "Function object " << name() << " needs rhoF > 0, rhoP > rhoF"
            << " and g nonzero in " << cloud.name() << " (for u_g, Ga and"
            << " Theta); they are " << rhoP_ << ", " << rhoF_ << " and " << g_
            << exit(FatalIOError);
    }
    return true;
}



// ************************************************************************* //
