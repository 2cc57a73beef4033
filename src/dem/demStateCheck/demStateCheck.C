// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demStateCheck: the checks of a demCloud's state where it enters (read or
    created) and after every evolve (non-finite values, overlaps far beyond
    contact)
\*---------------------------------------------------------------------------*/

#include "demStateCheck.H"
#include "runGuard.H"
#include "OStringStream.H"
#include "messagePrecision.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Findings listed per processor (the rest counted)
    const label maxListed = 10;

    //- The start of a finding's line: in parallel its processor, whose
    //  part of the state the index counts in
    string where()
    {
        OStringStream os;
        os<< "    ";
        if (Pstream::parRun())
        {
            os<< "processor " << Pstream::myProcNo() << ": ";
        }
        return os.str();
    }

    bool finite(const vector& v)
    {
        return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
    }

    const char* axis(const direction d)
    {
        static const char* names[3] = {"x", "y", "z"};
        return names[d];
    }
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::demStateCheck::maxOverlapFraction_ = 0.5;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demStateCheck::demStateCheck
(
    const word& cloudName,
    const fileName& dictName,
    const demDomain& domain,
    const demParticles& particles,
    const demGhosts& ghosts,
    const demNeighbourLists& lists
)
:
    cloudName_(cloudName),
    dictName_(dictName),
    domain_(domain),
    particles_(particles),
    ghosts_(ghosts),
    lists_(lists),
    dMin_(0)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::demStateCheck::deepestOverlap
(
    label& i,
    label& j,
    label& g
) const
{
    const vectorField& x = particles_.x();
    const scalarField& r = particles_.radius();
    const labelList& pairI = lists_.pairI();
    const labelList& pairJ = lists_.pairJ();
    const labelList& ghostPairI = lists_.ghostPairI();
    const labelList& ghostPairG = lists_.ghostPairG();
    scalar deepest = -GREAT;
    i = j = g = -1;
    forAll(pairI, p)
    {
        const label a = pairI[p], b = pairJ[p];
        const scalar o = r[a] + r[b] - mag(x[b] - x[a]);
        if (o > deepest)
        {
            deepest = o;
            i = a;
            j = b;
        }
    }
    forAll(ghostPairI, p)
    {
        const label a = ghostPairI[p], b = ghostPairG[p];
        const scalar o = r[a] + ghosts_.radius()[b] - mag(ghosts_.x()[b] - x[a]);
        if (o > deepest)
        {
            deepest = o;
            i = a;
            j = -1;
            g = b;
        }
    }
    return deepest;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demStateCheck::setSmallestDiameter()
{
    dMin_ = returnReduce
    (
        particles_.size() ? min(particles_.d()) : GREAT, minOp<scalar>()
    );
}


void Foam::demStateCheck::centres
(
    const scalar range,
    const string& source
) const
{
    // Before the rebuild: a centre that is not finite or lies outside the
    // walls would be taken to a cell by the migration
    const demParticles& p = particles_;
    const point& lo = domain_.lo();
    const point& hi = domain_.hi();
    const messagePrecision messages;    // the texts built here print as Info
    OStringStream found;
    label nBad = 0;
    forAll(p.x(), i)
    {
        const point& x = p.x()[i];
        OStringStream what;
        if (!finite(x) || !finite(p.U()[i]) || !finite(p.omega()[i]))
        {
            what<< " has a value that is not finite (U " << p.U()[i]
                << ", omega " << p.omega()[i] << ")";
        }
        else if (!(p.d()[i] > 0) || !std::isfinite(p.d()[i]))
        {
            what<< " has diameter " << p.d()[i]
                << "; allowed range is (0, inf)";
        }
        else
        {
            const scalar r = 0.5*p.d()[i];
            for (direction d = 0; d < 3; ++d)
            {
                const scalar L = hi[d] - lo[d];
                if (domain_.periodic()[d])
                {
                    // One period beyond: the rebuild wraps once
                    if (x[d] < lo[d] - L || x[d] >= hi[d] + L)
                    {
                        what<< " lies more than a period outside the domain"
                            << " in " << axis(d) << " [" << lo[d] << ", "
                            << hi[d] << ")";
                    }
                }
                else if (x[d] < lo[d] || x[d] > hi[d])
                {
                    what<< " lies outside the walls " << axis(d) << " = "
                        << lo[d] << " and " << hi[d];
                }
                else if (!p.fixed()[i])
                {
                    const scalar o = r - min(x[d] - lo[d], hi[d] - x[d]);
                    if (o > range)
                    {
                        what<< " overlaps the wall at " << axis(d) << " = "
                            << (x[d] - lo[d] < hi[d] - x[d] ? lo[d] : hi[d])
                            << " by " << o << " (" << o/range
                            << " Delta_c, " << o/p.d()[i] << " D)";
                    }
                }
            }
        }
        if (!what.str().empty() && nBad++ < maxListed)
        {
            found<< where().c_str() << "particle index " << i << " id " << p.id()[i]
                << " at " << x << " d " << p.d()[i] << what.str().c_str()
                << nl;
        }
    }
    if (nBad > maxListed)
    {
        found<< "    and " << nBad - maxListed << " more" << nl;
    }
    OStringStream head;
    head<< "The particle state of cloud " << cloudName_ << " (" << source.c_str()
        << ") is not one to start from:";
    OStringStream advice;
    advice<< "Every centre must lie within the domain (between the walls;"
        << " every coordinate, velocity and spin finite), and no mobile"
        << " sphere may overlap a wall or another sphere by more than the"
        << " force range Delta_c = " << range << ". Correct the state or"
        << " start from another time.";
    runGuard::stop(nBad > 0, head.str(), found.str(), advice.str());
}


void Foam::demStateCheck::pairs
(
    const scalar range,
    const string& source,
    const labelList& fileId
) const
{
    // After the rebuild, by the cloud's own lists (pairs within reach of
    // contact, at least one mobile): O(N), and ghost pairs in parallel
    label i, j, g;
    const scalar o = deepestOverlap(i, j, g);
    const bool bad = o > range;
    const messagePrecision messages;    // the texts built here print as Info
    OStringStream found;
    if (bad)
    {
        const demParticles& p = particles_;
        auto index = [&](const label id)
        {
            const label k = fileId.find(id);
            return k;
        };
        const label idJ = j >= 0 ? p.id()[j] : label((ghosts_.key()[g] & 0xffffffff)/27);
        const point xJ = j >= 0 ? p.x()[j] : ghosts_.x()[g];
        found<< where().c_str() << "particle index " << index(p.id()[i]) << " id " << p.id()[i]
            << " at " << p.x()[i] << " and particle ";
        if (j >= 0)
        {
            found<< "index " << index(idJ) << " ";
        }
        found<< "id " << idJ << " at " << xJ << " overlap by " << o
            << " (" << o/range << " Delta_c, "
            << o/min(p.d()[i], 2*(j >= 0 ? p.radius()[j] : ghosts_.radius()[g]))
            << " D)" << nl;
    }
    OStringStream head;
    head<< "The particle state of cloud " << cloudName_ << " (" << source.c_str()
        << ") is not one to start from:";
    OStringStream advice;
    advice<< "No sphere may overlap another by more than the force range"
        << " Delta_c = " << range << " (the deepest overlap of each processor"
        << " is listed). Correct the state or start from another time.";
    runGuard::stop(bad, head.str(), found.str(), advice.str());
}


void Foam::demStateCheck::evolved
(
    const scalar range,
    const word& timeName,
    const scalar kinetic,
    const scalar potential,
    const scalar overlap
) const
{
    // The same verdict everywhere: the values are reduced ones
    const scalar excess = overlap - range;
    if
    (
        std::isfinite(kinetic) && std::isfinite(potential)
     && !(excess > maxOverlapFraction_*dMin_)
    )
    {
        return;
    }
    const demParticles& p = particles_;
    const point& lo = domain_.lo();
    const point& hi = domain_.hi();
    const messagePrecision messages;    // the texts built here print as Info
    OStringStream found;
    label nBad = 0;
    forAll(p.x(), i)
    {
        if (!finite(p.x()[i]) || !finite(p.U()[i]) || !finite(p.omega()[i]))
        {
            if (nBad++ < maxListed)
            {
                found<< where().c_str() << "particle index " << i << " id " << p.id()[i]
                    << " at " << p.x()[i] << ": U " << p.U()[i] << " omega "
                    << p.omega()[i] << " external force " << p.fExt()[i]
                    << nl;
            }
        }
    }
    if (!nBad)
    {
        label i, j, g;
        const scalar o = deepestOverlap(i, j, g);
        if (o > maxOverlapFraction_*dMin_)
        {
            found<< where().c_str() << "particle id " << p.id()[i] << " at " << p.x()[i]
                << " and particle id "
                << (j >= 0 ? p.id()[j] : label((ghosts_.key()[g] & 0xffffffff)/27))
                << " at " << (j >= 0 ? p.x()[j] : ghosts_.x()[g])
                << " overlap by " << o << " (" << o/range
                << " Delta_c)" << nl;
        }
        forAll(p.x(), k)
        {
            for (const label d : domain_.wallDirs())
            {
                const scalar ow =
                    p.radius()[k] - min(p.x()[k][d] - lo[d], hi[d] - p.x()[k][d]);
                if (!p.fixed()[k] && ow > maxOverlapFraction_*dMin_ && nBad++ < maxListed)
                {
                    found<< where().c_str() << "particle index " << k << " id " << p.id()[k]
                        << " at " << p.x()[k] << " overlaps the wall normal to "
                        << axis(d) << " by " << ow << " ("
                        << ow/range << " Delta_c)" << nl;
                }
            }
        }
    }
    OStringStream head;
    head<< "The particles of cloud " << cloudName_ << " went wrong at time "
        << timeName << ": ";
    if (std::isfinite(kinetic) && std::isfinite(potential))
    {
        head<< "the deepest overlap of a contact, " << excess << " ("
            << excess/range << " Delta_c), exceeds "
            << maxOverlapFraction_ << " of the smallest diameter " << dMin_;
    }
    else
    {
        head<< "a position, velocity or spin is not finite (kinetic energy "
            << kinetic << ", potential energy " << potential << ")";
    }
    OStringStream advice;
    advice<< "The state of the last write is kept. Lower deltaT or maxCo"
        << " (system/controlDict); with free spheres in a dense bed at a"
        << " coarse D/dx raise virtualMass (constant/immersedBoundaryProperties);"
        << " for innerFluid rigid use nPasses 1 (multi-direct forcing with the"
        << " rigid inner fluid is unstable at low density ratios); a stiffer"
        << " contact (knByWeight) or more substeps (substepsPerContact) in "
        << "constant/" << dictName_ << ".";
    runGuard::stop(true, head.str(), found.str(), advice.str());
}


// ************************************************************************* //
