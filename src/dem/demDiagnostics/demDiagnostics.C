// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demDiagnostics: the global sums of a demCloud, the summary of a step
    and the timing report
\*---------------------------------------------------------------------------*/

#include "demDiagnostics.H"
#include "contactModel.H"
#include "messagePrecision.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demDiagnostics::demDiagnostics
(
    const demProperties& props,
    const demParticles& particles,
    const demContacts& contacts
)
:
    props_(props),
    particles_(particles),
    contacts_(contacts),
    nRebuilds_(0),
    wallTime_(Zero),
    particleSteps_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::demDiagnostics::nParticles() const
{
    return returnReduce(particles_.size(), sumOp<label>());
}


Foam::scalar Foam::demDiagnostics::kineticEnergy() const
{
    const vectorField& U = particles_.U();
    const vectorField& omega = particles_.omega();
    scalar E = 0;
    forAll(U, i)
    {
        E +=
            0.5
           *(
                particles_.mass(i)*magSqr(U[i])
              + particles_.inertia(i)*magSqr(omega[i])
            );
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demDiagnostics::potentialEnergy() const
{
    const vectorField& x = particles_.x();
    scalar E = 0;
    forAll(x, i)
    {
        E -= props_.weight(particles_.d()[i]) & x[i];
    }
    return returnReduce(E, sumOp<scalar>());
}


Foam::scalar Foam::demDiagnostics::elasticEnergy() const
{
    return returnReduce(contacts_.elasticEnergy(), sumOp<scalar>());
}


Foam::scalar Foam::demDiagnostics::maxOverlap() const
{
    return returnReduce(contacts_.maxOverlap(), maxOp<scalar>());
}


Foam::scalar Foam::demDiagnostics::weightTimesDiameter() const
{
    const boolList& fixed = particles_.fixed();
    scalar s = 0;
    forAll(fixed, i)
    {
        if (!fixed[i])
        {
            s += mag(props_.weight(particles_.d()[i]))*particles_.d()[i];
        }
    }
    return returnReduce(s, sumOp<scalar>());
}


Foam::List<Foam::scalar> Foam::demDiagnostics::stepSums(scalar& overlap) const
{
    // One pass and two reductions for the whole summary (the same terms
    // as kineticEnergy(), potentialEnergy() and weightTimesDiameter())
    const demParticles& p = particles_;
    List<scalar> sums(nSums, Zero);
    forAll(p.x(), i)
    {
        const vector W(props_.weight(p.d()[i]));
        sums[fixedCount] += p.fixed()[i];
        sums[kinetic] +=
            0.5*(p.mass(i)*magSqr(p.U()[i]) + p.inertia(i)*magSqr(p.omega()[i]));
        sums[potential] -= W & p.x()[i];
        if (!p.fixed()[i])
        {
            sums[weightD] += mag(W)*p.d()[i];
        }
    }
    sums[count] = p.size();
    sums[contactCount] = contacts_.nContacts();
    sums[elastic] = contacts_.elasticEnergy();
    sums[limitedCount] = contacts_.nLimited();
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    scalar negOverlap = -contacts_.maxOverlap();
    reduce(negOverlap, minOp<scalar>());
    overlap = -negOverlap;
    return sums;
}


void Foam::demDiagnostics::printStart
(
    const word& cloudName,
    const bool restart,
    const Time& time,
    const contactModel& law,
    const label nSub,
    const bool holdAll
) const
{
    label nFixed = 0;
    for (const bool f : particles_.fixed())
    {
        nFixed += f;
    }
    Info<< "demCloud " << cloudName << ": " << nParticles() << " particles ("
        << returnReduce(nFixed, sumOp<label>()) << " fixed)"
        << (restart ? " read from time " : " created at time ")
        << time.timeName() << nl;
    law.writeInfo(Info);
    Info<< "    substeps per step: ";
    if (props_.nSubSteps())
    {
        Info<< props_.nSubSteps();
    }
    else
    {
        Info<< "auto (" << nSub << " for deltaT " << time.deltaTValue() << ")";
    }
    Info<< (holdAll ? "; all particles held fixed" : "");
    if (props_.prescribed())
    {
        Info<< "; mobile particles move with U " << props_.prescribedU()
            << " and omega " << props_.prescribedOmega();
    }
    Info<< nl << endl;
}


void Foam::demDiagnostics::print
(
    const List<scalar>& sums,
    const scalar overlap,
    const label nSub,
    const scalar range
) const
{
    const scalar K = sums[kinetic];
    const scalar WD = sums[weightD];
    Info<< "DEM: " << label(sums[count]) << " particles ("
        << label(sums[fixedCount]) << " fixed), " << nSub << " substeps, "
        << label(sums[contactCount] + 0.5) << " contacts, max overlap/Delta_c "
        << overlap/range << nl
        << "DEM dashpots: limited in " << label(sums[limitedCount] + 0.5)
        << " of " << label(sums[contactCount] + 0.5)
        << " contacts at the last substep" << endl;
    {
        // At the write precision: the energies' sum is checked to round-off
        const messagePrecision exact(IOstream::defaultPrecision());
        Info<< "DEM energy: kinetic " << K << " elastic " << sums[elastic]
            << " potential " << sums[potential] << " kinetic/(weight D) "
            << (WD > 0 ? K/WD : 0) << endl;
    }
    Info<< "DEM lists: " << nRebuilds_ << " builds" << endl;
}


void Foam::demDiagnostics::writeTiming(Ostream& os) const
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


// ************************************************************************* //
