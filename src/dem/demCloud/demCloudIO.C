// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demCloud: reading and writing the state; global diagnostics, the log
    line and the timing report
\*---------------------------------------------------------------------------*/

#include "demCloud.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::demCloud::readState()
{
    if (!particles_.read(mesh_, name_, contactForcesRead_))
    {
        return false;
    }
    const scalarField& d = particles_.d();
    makeContactModel
    (
        returnReduce(d.size() ? max(d) : scalar(0), maxOp<scalar>())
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
    const vectorField& U = particles_.U();
    const vectorField& omega = particles_.omega();
    scalar E = 0;
    forAll(U, i)
    {
        E += 0.5*(mass(i)*magSqr(U[i]) + inertia(i)*magSqr(omega[i]));
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demCloud::potentialEnergy() const
{
    const vectorField& x = particles_.x();
    scalar E = 0;
    forAll(x, i)
    {
        E -= weight(i) & x[i];
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demCloud::elasticEnergy() const
{
    return returnReduce(contacts_.elasticEnergy(), sumOp<scalar>());
}


Foam::scalar Foam::demCloud::maxOverlap() const
{
    return returnReduce(contacts_.maxOverlap(), maxOp<scalar>());
}


Foam::scalar Foam::demCloud::weightTimesDiameter() const
{
    const boolList& fixed = particles_.fixed();
    scalar s = 0;
    forAll(fixed, i)
    {
        if (!fixed[i])
        {
            s += mag(weight(i))*particles_.d()[i];
        }
    }
    return returnReduce(s, sumOp<scalar>());
}


void Foam::demCloud::writeState()
{
    // Wrapped into the domain, each particle on the processor owning its
    // centre; and the run goes on from a rebuild, as a restart does
    rebuild();

    // Owned centres lie in this processor's box
    const vectorField& x = particles_.x();
    labelList celli(x.size());
    forAll(x, i)
    {
        celli[i] = grid_.cellLabel(ghosts_.cellIjk(x[i]));
    }
    particles_.write(mesh_, name_, celli);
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
    const demParticles& p = particles_;
    List<scalar> sums(8, Zero);
    forAll(p.x(), i)
    {
        const vector W(weight(i));
        sums[1] += p.fixed()[i];
        sums[2] +=
            0.5*(mass(i)*magSqr(p.U()[i]) + inertia(i)*magSqr(p.omega()[i]));
        sums[3] -= W & p.x()[i];
        if (!p.fixed()[i])
        {
            sums[4] += mag(W)*p.d()[i];
        }
    }
    sums[0] = size();
    sums[5] = contacts_.nContacts();
    sums[6] = contacts_.elasticEnergy();
    sums[7] = contacts_.nLimited();
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    scalar overlap = -contacts_.maxOverlap();
    reduce(overlap, minOp<scalar>());
    checkEvolved(sums[2], sums[3], -overlap);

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
