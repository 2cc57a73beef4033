// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demStateFiles: the particle state as a lagrangian cloud
\*---------------------------------------------------------------------------*/

#include "demStateFiles.H"
#include "passiveParticleCloud.H"
#include "IOField.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Read field name of the cloud if any processor has it; check size
    template<class T>
    bool readField
    (
        const passiveParticleCloud& cloud,
        const word& name,
        List<T>& f,
        const label n,
        const bool required
    )
    {
        IOobject io(cloud.fieldIOobject(name, IOobject::MUST_READ));
        const bool here = io.typeHeaderOk<IOField<T>>(true);
        if (!returnReduce(here, orOp<bool>()))
        {
            if (required)
            {
                FatalErrorInFunction
                    << "The particle state in " << io.path() << " lacks the"
                    << " field " << name << exit(FatalError);
            }
            return false;
        }
        IOField<T> field(io, here);
        if (n >= 0 && field.size() != n)
        {
            FatalErrorInFunction
                << "Field " << field.objectPath() << " has " << field.size()
                << " values for " << n << " particles" << exit(FatalError);
        }
        f.transfer(field);
        return true;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demStateFiles::demStateFiles(const fvMesh& mesh, const word& cloudName)
:
    mesh_(mesh),
    name_(cloudName)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::demStateFiles::read(demParticles& p, bool& carryOver) const
{
    const passiveParticleCloud cloud(mesh_, name_, IDLList<passiveParticle>());

    vectorField x;
    if (!readField(cloud, "centre", x, -1, false))
    {
        return false;
    }
    const label n = x.size();
    scalarField d;
    vectorField U, omega;
    labelList id;
    readField(cloud, "d", d, n, true);
    readField(cloud, "U", U, n, true);
    readField(cloud, "omega", omega, n, true);
    readField(cloud, "id", id, n, true);
    vectorField Uold, omegaOld;
    const bool old =
        readField(cloud, "Uold", Uold, n, false)
     && readField(cloud, "omegaOld", omegaOld, n, false);
    // The force the coupling held over the last stage (its virtual mass
    // relaxes towards the fluid's): read so that a restart continues it
    vectorField fExt, tExt;
    const bool external =
        readField(cloud, "externalForce", fExt, n, false)
     && readField(cloud, "externalTorque", tExt, n, false);
    labelList fixedFlag;
    readField(cloud, "fixed", fixedFlag, n, true);
    boolList fixed(n);
    forAll(fixed, i)
    {
        fixed[i] = fixedFlag[i] != 0;
    }
    vectorField fc, tc;
    scalarField dampN, dampT;
    carryOver =
        readField(cloud, "contactForce", fc, n, false)
     && readField(cloud, "contactTorque", tc, n, false)
     && readField(cloud, "normalDampingRate", dampN, n, false)
     && readField(cloud, "tangentialDampingRate", dampT, n, false);

    forAll(d, i)
    {
        if (!(d[i] > 0))
        {
            FatalErrorInFunction
                << "Particle " << id[i] << " of the state at time "
                << mesh_.time().timeName() << " has diameter " << d[i]
                << "; allowed range is (0, inf)" << exit(FatalError);
        }
    }

    // At rest, without carry-over; then what the state holds
    p.create(id, d, x, fixed);
    p.U().transfer(U);
    p.omega().transfer(omega);
    if (old)
    {
        p.Uold().transfer(Uold);
        p.omegaOld().transfer(omegaOld);
    }
    else
    {
        p.Uold() = p.U();
        p.omegaOld() = p.omega();
    }
    p.fExt().setSize(n);
    p.tExt().setSize(n);
    p.fExt() = Zero;
    p.tExt() = Zero;
    if (external)
    {
        p.fExt().transfer(fExt);
        p.tExt().transfer(tExt);
    }
    if (carryOver)
    {
        p.fc().transfer(fc);
        p.tc().transfer(tc);
        List<demParticles::contactState>& cs = p.cs();
        forAll(cs, i)
        {
            cs[i].dampN = dampN[i];
            cs[i].dampT = dampT[i];
        }
    }
    return true;
}


void Foam::demStateFiles::write
(
    const demParticles& p,
    const labelUList& celli
) const
{
    passiveParticleCloud cloud(mesh_, name_, IDLList<passiveParticle>());
    forAll(p.x(), i)
    {
        passiveParticle* pp = new passiveParticle(mesh_, p.x()[i], celli[i]);
        pp->origId() = p.id()[i];
        pp->origProc() = 0;
        cloud.addParticle(pp);
    }
    cloud.write();

    // Full precision in ascii, so that a restart continues exactly
    const unsigned prec = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(prec, 17u));

    auto io = [&](const word& name)
    {
        return cloud.fieldIOobject(name, IOobject::NO_READ);
    };
    labelList fixed(p.size());
    forAll(fixed, i)
    {
        fixed[i] = p.fixed()[i];
    }
    IOField<vector>(io("centre"), p.x()).write();
    IOField<scalar>(io("d"), p.d()).write();
    IOField<vector>(io("U"), p.U()).write();
    IOField<vector>(io("omega"), p.omega()).write();
    IOField<label>(io("fixed"), fixed).write();
    IOField<label>(io("id"), p.id()).write();
    IOField<vector>(io("Uold"), p.Uold()).write();
    IOField<vector>(io("omegaOld"), p.omegaOld()).write();
    IOField<vector>(io("externalForce"), p.fExt()).write();
    IOField<vector>(io("externalTorque"), p.tExt()).write();
    IOField<vector>(io("contactForce"), p.fc()).write();
    IOField<vector>(io("contactTorque"), p.tc()).write();
    const List<demParticles::contactState>& cs = p.cs();
    scalarField dampN(p.size()), dampT(p.size());
    forAll(cs, i)
    {
        dampN[i] = cs[i].dampN;
        dampT[i] = cs[i].dampT;
    }
    IOField<scalar>(io("normalDampingRate"), dampN).write();
    IOField<scalar>(io("tangentialDampingRate"), dampT).write();

    IOstream::defaultPrecision(prec);
}


// ************************************************************************* //
