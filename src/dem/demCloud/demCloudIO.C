/*---------------------------------------------------------------------------*\
    demCloud: the state as a lagrangian cloud; global diagnostics and the
    log line
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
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


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::demCloud::readState()
{
    const passiveParticleCloud cloud
    (
        mesh_, name_, IDLList<passiveParticle>()
    );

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
    contactForcesRead_ =
        readField(cloud, "contactForce", fc_, n, false)
     && readField(cloud, "contactTorque", tc_, n, false)
     && readField(cloud, "normalDampingRate", dampN, n, false)
     && readField(cloud, "tangentialDampingRate", dampT, n, false);
    if (!contactForcesRead_)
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
                << mesh_.time().timeName() << " has diameter " << d_[i]
                << "; allowed range is (0, inf)" << exit(FatalError);
        }
    }
    makeContactModel
    (
        returnReduce(d_.size() ? max(d_) : scalar(0), maxOp<scalar>())
    );
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demCloud::nParticles() const
{
    return returnReduce(size(), sumOp<label>());
}


Foam::scalar Foam::demCloud::kineticEnergy() const
{
    scalar E = 0;
    forAll(x_, i)
    {
        E += 0.5*(mass(i)*magSqr(U_[i]) + inertia(i)*magSqr(omega_[i]));
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demCloud::potentialEnergy() const
{
    scalar E = 0;
    forAll(x_, i)
    {
        E -= weight(i) & x_[i];
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demCloud::elasticEnergy() const
{
    return returnReduce(elasticEnergy_, sumOp<scalar>());
}


Foam::scalar Foam::demCloud::maxOverlap() const
{
    return returnReduce(maxOverlap_, maxOp<scalar>());
}


Foam::scalar Foam::demCloud::weightTimesDiameter() const
{
    scalar s = 0;
    forAll(x_, i)
    {
        if (!fixed_[i])
        {
            s += mag(weight(i))*d_[i];
        }
    }
    return returnReduce(s, sumOp<scalar>());
}


void Foam::demCloud::writeState()
{
    // Wrapped into the domain, each particle on the processor owning its
    // centre; and the run goes on from a rebuild, as a restart does
    rebuild();

    passiveParticleCloud cloud(mesh_, name_, IDLList<passiveParticle>());
    forAll(x_, i)
    {
        // Owned centres lie in this processor's box
        const label celli = grid_.cellLabel(cellIjk(x_[i]));
        passiveParticle* p = new passiveParticle(mesh_, x_[i], celli);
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


void Foam::demCloud::write()
{
    if (mesh_.time().writeTime())
    {
        writeState();
    }
}


void Foam::demCloud::writeTiming(Ostream& os) const
{
    const char* parts[4] =
    {
        "contacts", "sums, kicks and drift", "ghosts and list check",
        "list rebuilds"
    };
    scalar total = 0;
    for (const scalar t : wallTime_)
    {
        total += t;
    }
    const scalar n = max(particleSteps_, scalar(1));
    os  << "DEM timing (processor " << Pstream::myProcNo() << ", "
        << particleSteps_ << " particle-substeps, " << nRebuilds_
        << " list builds): " << total << " s, " << 1e9*total/n
        << " ns per particle-substep" << nl;
    forAll(wallTime_, k)
    {
        os  << "    " << parts[k] << ": " << wallTime_[k] << " s, "
            << 1e9*wallTime_[k]/n << " ns per particle-substep" << nl;
    }
    os  << endl;
}


void Foam::demCloud::report(const label nSub) const
{
    // One pass and two reductions for the whole summary
    // (the same terms as kineticEnergy(), potentialEnergy() and
    // weightTimesDiameter())
    List<scalar> sums(8, Zero);
    forAll(x_, i)
    {
        const vector W(weight(i));
        sums[1] += fixed_[i];
        sums[2] += 0.5*(mass(i)*magSqr(U_[i]) + inertia(i)*magSqr(omega_[i]));
        sums[3] -= W & x_[i];
        if (!fixed_[i])
        {
            sums[4] += mag(W)*d_[i];
        }
    }
    sums[0] = size();
    sums[5] = nContacts_;
    sums[6] = elasticEnergy_;
    sums[7] = nLimited_;
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    scalar overlap = -maxOverlap_;
    reduce(overlap, minOp<scalar>());

    const scalar K = sums[2];
    const scalar WD = sums[4];
    Info<< "DEM: " << label(sums[0]) << " particles (" << label(sums[1])
        << " fixed), " << nSub << " substeps, " << label(sums[5] + 0.5)
        << " contacts, max overlap/Delta_c " << -overlap/contact_->range()
        << nl
        << "DEM dashpots: limited in " << label(sums[7] + 0.5) << " of "
        << label(sums[5] + 0.5) << " contacts at the last substep" << nl
        << "DEM energy: kinetic " << K << " elastic " << sums[6]
        << " potential " << sums[3] << " kinetic/(weight D) "
        << (WD > 0 ? K/WD : 0) << nl
        << "DEM lists: " << nRebuilds_ << " builds" << endl;
}


// ************************************************************************* //
