// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    flowStatistics: plane- and time-averaged channel statistics
\*---------------------------------------------------------------------------*/

#include "flowStatistics.H"
#include "cartesianGrid.H"
#include "checkedInput.H"
#include "IOdictionary.H"
#include "Time.H"
#include "processorFvPatch.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(flowStatistics, 0);
    addToRunTimeSelectionTable(functionObject, flowStatistics, dictionary);
}
}

namespace
{
    // Per layer: U (3), the upper triangle of U U (6), p
    const Foam::label nSums = 10;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::flowStatistics::findWalls
(
    const dictionary& dict
)
{
    const volVectorField& U = lookupObject<volVectorField>("U");

    // Walls fix U; slip does not.  [bottom, top] x [wall, slip]
    boolList found(4, false);
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fp = mesh_.boundary()[patchi];
        if (fp.coupled() || fp.size() == 0)
        {
            continue;
        }
        const scalar ny = fp.nf()()[0].y();
        if (mag(ny) > 0.5)
        {
            const bool wall = U.boundaryField()[patchi].fixesValue();
            found[(ny > 0 ? 2 : 0) + (wall ? 0 : 1)] = true;
        }
    }
    forAll(found, i)
    {
        reduce(found[i], orOp<bool>());
    }

    const cartesianGrid& grid = cartesianGrid::New(mesh_);
    if (!found[0] || found[1] || found[2] == found[3] || grid.periodic(1))
    {
        FatalIOErrorInFunction(dict)
            << "flowStatistics " << name() << ": the bottom boundary (y min)"
            << " must be a wall (U fixes its value, e.g. noSlip) and the top"
            << " one (y max) a wall or slip, with x and z periodic; found"
            << " bottom wall " << found[0] << ", bottom slip " << found[1]
            << ", top wall " << found[2] << ", top slip " << found[3]
            << ", y periodic " << grid.periodic(1)
            << exit(FatalIOError);
    }
    bottomWall_ = true;
    topWall_ = found[2];
}


void Foam::functionObjects::flowStatistics::planeMeans
(
    vectorField& U,
    symmTensorField& UU,
    scalarField& p,
    scalarField& VU
) const
{
    const cartesianGrid& grid = cartesianGrid::New(mesh_);
    const volVectorField& Uvol = lookupObject<volVectorField>("U");
    const vectorField& Uc = Uvol;
    const scalarField& pc = lookupObject<volScalarField>("p");
    const surfaceScalarField& phi = lookupObject<surfaceScalarField>("phi");
    const vectorField& Sf = mesh_.Sf();

    // Layer sums, then the y-face sums of v_f u_f (face j lies below layer j)
    scalarField sums(nSums*ny_ + ny_ + 1, Zero);
    scalar* faceSums = &sums[nSums*ny_];
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    forAll(nei, facei)
    {
        const scalar sy = Sf[facei].y();
        if (mag(sy) > 0.5*mag(Sf[facei]))
        {
            faceSums[max(grid.ijk(own[facei]).y(), grid.ijk(nei[facei]).y())] +=
                phi[facei]/sy*0.5*(Uc[own[facei]].x() + Uc[nei[facei]].x());
        }
    }
    // Faces to a processor above (those below are counted there)
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fp = mesh_.boundary()[patchi];
        if (!isA<processorFvPatch>(fp))
        {
            continue;
        }
        const vectorField Unb(Uvol.boundaryField()[patchi].patchNeighbourField());
        const vectorField& Sp = fp.Sf();
        const labelUList& cells = fp.faceCells();
        forAll(cells, i)
        {
            if (Sp[i].y() > 0.5*mag(Sp[i]))
            {
                faceSums[grid.ijk(cells[i]).y() + 1] +=
                    phi.boundaryField()[patchi][i]/Sp[i].y()
                   *0.5*(Uc[cells[i]].x() + Unb[i].x());
            }
        }
    }

    forAll(Uc, celli)
    {
        const vector& u = Uc[celli];
        scalar* s = &sums[nSums*grid.ijk(celli).y()];
        s[0] += u.x();
        s[1] += u.y();
        s[2] += u.z();
        s[3] += u.x()*u.x();
        s[4] += u.x()*u.y();
        s[5] += u.x()*u.z();
        s[6] += u.y()*u.y();
        s[7] += u.y()*u.z();
        s[8] += u.z()*u.z();
        s[9] += pc[celli];
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    sums /= scalar(nPlane_);

    U.setSize(ny_);
    UU.setSize(ny_);
    p.setSize(ny_);
    VU = SubField<scalar>(sums, ny_ + 1, nSums*ny_);
    for (label j = 0; j < ny_; ++j)
    {
        const scalar* s = &sums[nSums*j];
        U[j] = vector(s[0], s[1], s[2]);
        UU[j] = symmTensor(s[3], s[4], s[5], s[6], s[7], s[8]);
        p[j] = s[9];
    }
}


Foam::Pair<Foam::scalar>
Foam::functionObjects::flowStatistics::wallShear(const vectorField& U) const
{
    return Pair<scalar>
    (
        nu_*U.first().x()/(0.5*dy_),
        topWall_ ? nu_*U.last().x()/(0.5*dy_) : 0
    );
}


Foam::scalar Foam::functionObjects::flowStatistics::h() const
{
    return (topWall_ ? 0.5 : 1.0)*ny_*dy_;
}


Foam::IOobject Foam::functionObjects::flowStatistics::stateObject
(
    IOobject::readOption r
) const
{
    return IOobject
    (
        name(), time_.timeName(), "uniform", mesh_, r, IOobject::NO_WRITE, false
    );
}


void Foam::functionObjects::flowStatistics::readState()
{
    IOdictionary state(stateObject(IOobject::READ_IF_PRESENT));
    if (!state.found("sumU"))
    {
        return;
    }

    const scalar start = state.get<scalar>("averagingStart");
    if (mag(start - averagingStart_) > SMALL*max(1, mag(start)))
    {
        FatalIOErrorInFunction(state)
            << "The statistics in " << state.objectPath() << " were averaged"
            << " from time " << start << ", but averagingStart of "
            << name() << " is " << averagingStart_ << ": set it back to "
            << start << ", or remove that file to start the averages afresh"
            << exit(FatalIOError);
    }
    avgTime_ = state.get<scalar>("averagingTime");
    nSamples_ = state.get<label>("samples");
    sumU_ = state.get<vectorField>("sumU");
    sumUU_ = state.get<symmTensorField>("sumUU");
    sumP_ = state.get<scalarField>("sumP");
    sumVU_ = state.get<scalarField>("sumVU");
    if
    (
        sumU_.size() != ny_ || sumUU_.size() != ny_ || sumP_.size() != ny_
     || sumVU_.size() != ny_ + 1
    )
    {
        FatalIOErrorInFunction(state)
            << "The sums in " << state.objectPath() << " have " << sumU_.size()
            << " layers; the mesh has " << ny_ << exit(FatalIOError);
    }
    Info<< type() << " " << name() << ": continuing the averages of "
        << avgTime_ << " s (" << nSamples_ << " samples) from "
        << state.objectPath() << endl;
}


void Foam::functionObjects::flowStatistics::writeState() const
{
    IOdictionary state(stateObject(IOobject::NO_READ));
    state.add("averagingStart", averagingStart_);
    state.add("averagingTime", avgTime_);
    state.add("samples", nSamples_);
    state.add("sumU", sumU_);
    state.add("sumUU", sumUU_);
    state.add("sumP", sumP_);
    state.add("sumVU", sumVU_);

    // ASCII at full precision whatever the writeFormat (the entries are
    // text tokens), so that a restart continues the sums exactly
    const unsigned int precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
    IOstream::defaultPrecision(precision);
}


void Foam::functionObjects::flowStatistics::writeHistory
(
    const vectorField& U,
    const symmTensorField& UU
)
{
    if (!history_.valid())
    {
        return;
    }
    vector var(Zero);
    scalar Ub = 0;
    forAll(U, j)
    {
        var += vector
        (
            UU[j].xx() - sqr(U[j].x()),
            UU[j].yy() - sqr(U[j].y()),
            UU[j].zz() - sqr(U[j].z())
        );
        Ub += U[j].x();
    }
    var /= scalar(ny_);
    const Pair<scalar> tau = wallShear(U);

    history_()
        << time_.timeName() << tab << tau.first() << tab << tau.second()
        << tab << Foam::sqrt(max(var.x(), 0)) << tab
        << Foam::sqrt(max(var.y(), 0)) << tab << Foam::sqrt(max(var.z(), 0))
        << tab << Ub/ny_ << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::flowStatistics::flowStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    averagingStart_(0),
    nu_(0),
    bottomWall_(true),
    topWall_(true),
    ny_(0),
    dy_(0),
    y0_(0),
    nPlane_(0),
    avgTime_(0),
    nSamples_(0),
    executedIndex_(-1),
    writtenIndex_(-1)
{
    read(dict);

    const IOdictionary& transport =
        mesh_.lookupObject<IOdictionary>("transportProperties");
    nu_ = dimensionedScalar("nu", dimViscosity, transport).value();

    const cartesianGrid& grid = cartesianGrid::New(mesh_);
    ny_ = grid.nCells().y();
    dy_ = grid.spacing().y();
    y0_ = grid.origin().y();
    nPlane_ = grid.nCells().x()*grid.nCells().z();
    sumU_.setSize(ny_, Zero);
    sumUU_.setSize(ny_, Zero);
    sumP_.setSize(ny_, Zero);
    sumVU_.setSize(ny_ + 1, Zero);

    findWalls(dict);
    readState();

    Info<< type() << " " << name << ": " << (topWall_ ? "closed" : "open")
        << " channel, " << ny_ << " layers, h " << h() << ", nu " << nu_
        << ", averaging from " << averagingStart_ << endl;

    if (Pstream::master())
    {
        const fileName dir
        (
            time_.globalPath()/functionObject::outputPrefix/name
           /time_.timeName()
        );
        mkDir(dir);
        history_.reset(new OFstream(dir/"history.dat"));
        history_().precision(12);
        history_()
            << "# time  tauBottom tauTop (wall shear stress/rho, m^2/s^2)"
            << "  uRms vRms wRms (m/s: rms about the plane means, averaged"
            << " over the layers)  Ubulk (m/s)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::flowStatistics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    checkedInput::checkKeywords
    (
        dict,
        {
            "type", "libs", "region", "enabled", "log", "timeStart",
            "timeEnd", "writeControl", "writeInterval", "averagingStart"
        }
    );
    if (!dict.found("writeControl"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'writeControl' is missing in dictionary "
            << dict.name() << "; give writeTime (profiles at the solver's"
            << " write times) or another time control (timeStep, runTime,"
            << " adjustableRunTime, clockTime, cpuTime, onEnd)"
            << exit(FatalIOError);
    }
    averagingStart_ = checkedInput::get<scalar>
    (
        dict, "averagingStart", 0, checkedInput::inf
    );
    return true;
}


bool Foam::functionObjects::flowStatistics::execute()
{
    if (time_.timeIndex() == executedIndex_)
    {
        return true;
    }
    executedIndex_ = time_.timeIndex();

    vectorField U;
    symmTensorField UU;
    scalarField p, VU;
    planeMeans(U, UU, p, VU);
    writeHistory(U, UU);

    // A step counts when its midpoint lies in the averaging interval
    const scalar dt = time_.deltaTValue();
    if (time_.value() - 0.5*dt >= averagingStart_)
    {
        forAll(U, j)
        {
            sumU_[j] += dt*U[j];
            sumUU_[j] += dt*UU[j];
            sumP_[j] += dt*p[j];
        }
        sumVU_ += dt*VU;
        avgTime_ += dt;
        ++nSamples_;
    }

    if (time_.writeTime())
    {
        writeState();
    }
    return true;
}


bool Foam::functionObjects::flowStatistics::write()
{
    if (time_.timeIndex() == writtenIndex_)
    {
        return true;
    }
    writtenIndex_ = time_.timeIndex();

    if (avgTime_ <= 0)
    {
        Info<< type() << " " << name() << ": averaging starts at "
            << averagingStart_ << "; nothing to write yet" << endl;
        return true;
    }

    const vectorField U(sumU_/avgTime_);
    const scalarField p(sumP_/avgTime_);
    const Pair<scalar> tau = wallShear(U);
    const scalar tauW = topWall_ ? 0.5*(tau.first() + tau.second()) : tau.first();
    const scalar uTau = Foam::sqrt(max(tauW, 0));
    const scalar ReTau = uTau*h()/nu_;

    Info<< type() << " " << name() << ": averaged over " << avgTime_
        << " s (" << nSamples_ << " samples): u_tau " << uTau
        << ", Re_tau " << ReTau << endl;

    if (!Pstream::master())
    {
        return true;
    }
    const fileName dir
    (
        time_.globalPath()/functionObject::outputPrefix/name()
       /time_.timeName()
    );
    mkDir(dir);
    OFstream os(dir/"profiles.dat");
    os.precision(12);
    os  << "# flowStatistics: means over the x-z planes and over time" << nl
        << "# averagingStart " << averagingStart_ << " time "
        << time_.timeName() << " averagingTime " << avgTime_
        << " samples " << nSamples_ << nl
        << "# channel " << (topWall_ ? "closed" : "open") << " h " << h()
        << " nu " << nu_ << " y0 " << y0_ << nl
        << "# tauBottom " << tau.first() << " tauTop " << tau.second()
        << " uTau " << uTau << " ReTau " << ReTau << nl
        << "# y yPlus U V W uu vv ww uv uw vw p nuDUdy totalStress"
        << "  (yPlus from the bottom wall; uu.. = <u'u'>..; nuDUdy and"
        << " totalStress = nu dU/dy - <u'v'> from the face fluxes, mean of"
        << " the layer's two faces)" << nl;

    // nu dU/dy and the total stress at the y-faces (walls: the wall flux)
    scalarField viscous(ny_ + 1), total(ny_ + 1);
    for (label f = 0; f <= ny_; ++f)
    {
        viscous[f] =
            f == 0 ? tau.first()
          : f == ny_ ? -tau.second()
          : nu_*(U[f].x() - U[f-1].x())/dy_;
        total[f] = viscous[f] - sumVU_[f]/avgTime_;
    }

    forAll(U, j)
    {
        const symmTensor R(sumUU_[j]/avgTime_ - sqr(U[j]));
        const scalar nuDUdy = 0.5*(viscous[j] + viscous[j+1]);
        const scalar totalStress = 0.5*(total[j] + total[j+1]);
        const scalar y = (j + 0.5)*dy_;

        os  << y0_ + y << tab << y*uTau/nu_ << tab
            << U[j].x() << tab << U[j].y() << tab << U[j].z() << tab
            << R.xx() << tab << R.yy() << tab << R.zz() << tab
            << R.xy() << tab << R.xz() << tab << R.yz() << tab
            << p[j] << tab << nuDUdy << tab << totalStress << nl;
    }
    return true;
}


// ************************************************************************* //
