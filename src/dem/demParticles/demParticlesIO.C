// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demParticles: the state as a lagrangian cloud
\*---------------------------------------------------------------------------*/

#include "demParticles.H"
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::demParticles::read
(
    const fvMesh& mesh,
    const word& name,
    bool& carryOver
)
{
    const passiveParticleCloud cloud(mesh, name, IDLList<passiveParticle>());

    vectorField x;
    if (!readField(cloud, "centre", x, -1, false))
    {
        return false;
    }
    const label n = x.size();
    x_.transfer(x);
    readField(cloud, "d", d_, n, true);
    readField(cloud, "U", U_, n, true);
    readField(cloud, "omega", omega_, n, true);
    readField(cloud, "id", id_, n, true);
    if
    (
        !readField(cloud, "Uold", Uold_, n, false)
     || !readField(cloud, "omegaOld", omegaOld_, n, false)
    )
    {
        Uold_ = U_;
        omegaOld_ = omega_;
    }
    // The force the coupling held over the last stage (its virtual mass
    // relaxes towards the fluid's): read so that a restart continues it
    if
    (
        !readField(cloud, "externalForce", fExt_, n, false)
     || !readField(cloud, "externalTorque", tExt_, n, false)
    )
    {
        fExt_.setSize(n);
        tExt_.setSize(n);
        fExt_ = Zero;
        tExt_ = Zero;
    }
    labelList fixed;
    readField(cloud, "fixed", fixed, n, true);
    fixed_.setSize(n);
    forAll(fixed, i)
    {
        fixed_[i] = fixed[i] != 0;
    }

    scalarField dampN, dampT;
    carryOver =
        readField(cloud, "contactForce", fc_, n, false)
     && readField(cloud, "contactTorque", tc_, n, false)
     && readField(cloud, "normalDampingRate", dampN, n, false)
     && readField(cloud, "tangentialDampingRate", dampT, n, false);
    if (!carryOver)
    {
        fc_.setSize(n, Zero);
        tc_.setSize(n, Zero);
        dampN.setSize(n, Zero);
        dampT.setSize(n, Zero);
    }
    cs_.setSize(n);
    forAll(cs_, i)
    {
        cs_[i].dampN = dampN[i];
        cs_[i].dampT = dampT[i];
    }

    forAll(d_, i)
    {
        if (!(d_[i] > 0))
        {
            FatalErrorInFunction
                << "Particle " << id_[i] << " of the state at time "
                << mesh.time().timeName() << " has diameter " << d_[i]
                << "; allowed range is (0, inf)" << exit(FatalError);
        }
    }
    return true;
}


void Foam::demParticles::write
(
    const fvMesh& mesh,
    const word& name,
    const labelUList& celli
) const
{
    passiveParticleCloud cloud(mesh, name, IDLList<passiveParticle>());
    forAll(x_, i)
    {
        passiveParticle* p = new passiveParticle(mesh, x_[i], celli[i]);
        p->origId() = id_[i];
        p->origProc() = 0;
        cloud.addParticle(p);
    }
    cloud.write();

    // Full precision in ascii, so that a restart continues exactly
    const unsigned prec = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(prec, 17u));

    auto io = [&](const word& name)
    {
        return cloud.fieldIOobject(name, IOobject::NO_READ);
    };
    labelList fixed(size());
    forAll(fixed, i)
    {
        fixed[i] = fixed_[i];
    }
    IOField<vector>(io("centre"), x_).write();
    IOField<scalar>(io("d"), d_).write();
    IOField<vector>(io("U"), U_).write();
    IOField<vector>(io("omega"), omega_).write();
    IOField<label>(io("fixed"), fixed).write();
    IOField<label>(io("id"), id_).write();
    IOField<vector>(io("Uold"), Uold_).write();
    IOField<vector>(io("omegaOld"), omegaOld_).write();
    IOField<vector>(io("externalForce"), fExt_).write();
    IOField<vector>(io("externalTorque"), tExt_).write();
    IOField<vector>(io("contactForce"), fc_).write();
    IOField<vector>(io("contactTorque"), tc_).write();
    scalarField dampN(size()), dampT(size());
    forAll(cs_, i)
    {
        dampN[i] = cs_[i].dampN;
        dampT[i] = cs_[i].dampT;
    }
    IOField<scalar>(io("normalDampingRate"), dampN).write();
    IOField<scalar>(io("tangentialDampingRate"), dampT).write();

    IOstream::defaultPrecision(prec);
}


// ************************************************************************* //
