// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demNeighbourLists: the lists, the candidates and the check of the lists
\*---------------------------------------------------------------------------*/

#include "demNeighbourLists.H"
#include "contactModel.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demNeighbourLists::demNeighbourLists
(
    const point& lo,
    const point& hi,
    const FixedList<bool, 3>& periodic,
    const labelUList& wallDirs
)
:
    lo_(lo),
    hi_(hi),
    periodic_(periodic),
    wallDirs_(wallDirs),
    skin_(0),
    cutoff_(0),
    candidateMargin_(0),
    wallLo_(Zero),
    wallHi_(Zero),
    candidatesFound_(false),
    candidateMove_(0),
    moveBound_(0),
    maxSpeed_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demNeighbourLists::setup
(
    const scalar dMax,
    const scalar range,
    neighbourExchange& exchange
)
{
    const scalar rMax = 0.5*dMax;
    skin_ = 0.1*dMax;
    candidateMargin_ = 0.1*skin_;
    cutoff_ = dMax + range + skin_;
    exchange.require(cutoff_);
    for (direction d = 0; d < 3; ++d)
    {
        // Until the next rebuild a particle moves less than half the skin
        const scalar reach = rMax + range + 0.5*skin_;
        const scalar margin = 1e-9*(mag(lo_[d]) + mag(hi_[d]) + reach);
        wallLo_[d] = periodic_[d] ? -GREAT : lo_[d] + reach + margin;
        wallHi_[d] = periodic_[d] ? GREAT : hi_[d] - reach - margin;
    }

    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d] && hi_[d] - lo_[d] < cutoff_)
        {
            FatalErrorInFunction
                << "The periodic length " << hi_[d] - lo_[d] << " in"
                << " direction " << label(d) << " is shorter than 1.1 times"
                << " the largest diameter plus the force range (" << cutoff_ << ");"
                << " enlarge the domain" << exit(FatalError);
        }
    }
}


void Foam::demNeighbourLists::rebuilt(const demParticles& particles)
{
    xBuild_ = particles.x();
    moveBound_ = 0;
    candidatesFound_ = false;
    findWallCandidates(particles);
}


const Foam::UList<Foam::dem::contactJob>& Foam::demNeighbourLists::jobs
(
    const demParticles& particles,
    const demGhosts& ghosts,
    const scalar dt
)
{
    // The surfaces were at the substep's start at most the relative
    // displacement dt |U_j - U_i| <= 2 dt maxSpeed_ farther from each other
    // than now: a pair within reach then is within that slack now.  The
    // candidates found with a margin more serve until the displacements
    // since may have used it up.
    const scalar slack = 2*dt*maxSpeed_;
    candidateMove_ += slack;
    if (!candidatesFound_ || candidateMove_ > candidateMargin_)
    {
        findCandidates(particles, ghosts, slack + candidateMargin_);
    }
    return jobs_;
}


void Foam::demNeighbourLists::build
(
    const demParticles& particles,
    const demGhosts& ghosts,
    const demKeyGrid& keys,
    const contactModel& law
)
{
    const scalar reach = law.range() + skin_;
    const vectorField& x = particles.x();
    const scalarField& radius = particles.radius();
    const boolList& fixed = particles.fixed();
    const scalarField& mass = particles.masses();
    const scalarField& invMass = particles.invMass();
    const List<sortKey>& key = particles.key();
    const vectorField& gX = ghosts.x();
    const scalarField& gRadius = ghosts.radius();

    // The owned particles are stored by cell of the key grid (cells no
    // smaller than the reach), x fastest (demKeyGrid::sort): the particles
    // of a row of three cells are one range of indices.  The rows of the
    // cells (cx - 1 .. cx + 1, cy, cz) in the local key range, clipped
    const labelVector n(keys.nLocal());
    const labelList& start = keys.cellStart();
    auto row = [&]
    (
        const labelVector& c,
        const label dy,
        const label dz,
        label& q0,
        label& q1
    )
    {
        const label y = c.y() + dy;
        const label z = c.z() + dz;
        q0 = q1 = 0;
        if (y >= 0 && y < n.y() && z >= 0 && z < n.z())
        {
            const label first = n.x()*(y + n.y()*z);
            q0 = start[first + max(c.x() - 1, 0)];
            q1 = start[first + min(c.x() + 1, n.x() - 1) + 1];
        }
    };

    // Owned pairs once, from the end in the smaller cell (or first in a
    // cell): the rest of its own cell and the next, the row above, the
    // plane above.  Those come in increasing index, so the pairs are in
    // key order (storage order is key order) as found.
    DynamicList<label>& pairA = pairI_;
    DynamicList<label>& pairB = pairJ_;
    pairA.clear();
    pairB.clear();
    forAll(x, i)
    {
        const point& xi = x[i];
        const scalar ri = radius[i];
        const bool fi = fixed[i];
        const labelVector c(keys.localCell(xi));
        auto scan = [&](const label q0, const label q1)
        {
            for (label q = q0; q < q1; ++q)
            {
                if
                (
                    !(fi && fixed[q])
                 && magSqr(x[q] - xi) < sqr(ri + radius[q] + reach)
                )
                {
                    pairA.append(i);
                    pairB.append(q);
                }
            }
        };
        const label cell = c.x() + n.x()*(c.y() + n.y()*c.z());
        scan(i + 1, start[cell + (c.x() + 1 < n.x() ? 2 : 1)]);
        label q0, q1;
        row(c, 1, 0, q0, q1);
        scan(q0, q1);
        for (label dy = -1; dy <= 1; ++dy)
        {
            row(c, dy, 1, q0, q1);
            scan(q0, q1);
        }
    }
    const label nPairs = pairA.size();

    // Ghost pairs from the ghost side: the owned mobile particles in the
    // 27 cells around its cell (clamped into the local range: a ghost is
    // within the reach of the box, so its partners lie in the edge cells)
    DynamicList<label>& ghostI = ghostPairI_;
    DynamicList<label>& ghostG = ghostPairG_;
    ghostI.clear();
    ghostG.clear();
    forAll(gX, g)
    {
        const point& xg = gX[g];
        const scalar rg = gRadius[g];
        const labelVector c(keys.localCell(xg));
        for (label dz = -1; dz <= 1; ++dz)
        {
            for (label dy = -1; dy <= 1; ++dy)
            {
                label q0, q1;
                row(c, dy, dz, q0, q1);
                for (label q = q0; q < q1; ++q)
                {
                    if
                    (
                        !fixed[q]
                     && magSqr(xg - x[q]) < sqr(radius[q] + rg + reach)
                    )
                    {
                        ghostI.append(q);
                        ghostG.append(g);
                    }
                }
            }
        }
    }


    // Ghost pairs in the order of their keys
    const label nGhostPairs = ghostG.size();
    ghostPairKeyMin_.setSize(nGhostPairs);
    ghostPairKeyMax_.setSize(nGhostPairs);
    {
        labelList& order = order_;
        order = identity(nGhostPairs);
        List<sortKey> kMin(nGhostPairs), kMax(nGhostPairs);
        for (label p = 0; p < nGhostPairs; ++p)
        {
            const sortKey a = key[ghostI[p]];
            const sortKey b = ghosts.key()[ghostG[p]];
            kMin[p] = min(a, b);
            kMax[p] = max(a, b);
        }
        std::sort
        (
            order.begin(),
            order.end(),
            [&](const label a, const label b)
            {
                return kMin[a] < kMin[b] || (kMin[a] == kMin[b] && kMax[a] < kMax[b]);
            }
        );
        labelList sortedI(nGhostPairs), sortedG(nGhostPairs);
        forAll(order, k)
        {
            sortedI[k] = ghostI[order[k]];
            sortedG[k] = ghostG[order[k]];
            ghostPairKeyMin_[k] = kMin[order[k]];
            ghostPairKeyMax_[k] = kMax[order[k]];
        }
        ghostI = sortedI;
        ghostG = sortedG;
    }


    // Each pair's reach of contact, the exact test (|r| - (r_i + r_j) <
    // Delta_c) widened by a margin of round-off, and the rest of its data
    const scalar range = law.range();
    const scalar margin = 1 + 1e-10;
    pairCut_.setSize(nPairs);
    pairData_.setSize(nPairs);
    ghostPairCut_.setSize(nGhostPairs);
    ghostPairData_.setSize(nGhostPairs);

    // The dashpots of the last effective mass (few distinct values)
    scalar mLast = -1, cnLast = 0, ctLast = 0;
    auto damping = [&](pairData& d)
    {
        if (d.mEff != mLast)
        {
            mLast = d.mEff;
            law.damping(mLast, cnLast, ctLast);
        }
        d.cn = cnLast;
        d.ct = ctLast;
    };

    // A pair of owned particle i and partner j (radius, mass, inverse
    // mass, fixed?); the force goes to j if toJ; share: of the count
    auto setPair = [&]
    (
        pairData& d,
        scalar& cut,
        const label i,
        const scalar rj,
        const scalar mj,
        const scalar invMj,
        const bool fixedJ,
        const bool toJ,
        const scalar share
    )
    {
        const scalar mi = mass[i];
        cut = (radius[i] + rj + range)*margin;
        d.toI = !fixed[i];
        d.toJ = toJ;
        d.mEff = fixed[i] ? mj : fixedJ ? mi : mi*mj/(mi + mj);
        damping(d);
        d.ri = radius[i];
        d.rj = rj;
        d.invMi = invMass[i];
        d.invMj = invMj;
        d.share = share;
    };
    for (label p = 0; p < nPairs; ++p)
    {
        const label j = pairB[p];
        setPair
        (
            pairData_[p], pairCut_[p], pairA[p], radius[j], mass[j],
            invMass[j], fixed[j], !fixed[j], 1
        );
    }
    for (label p = 0; p < nGhostPairs; ++p)
    {
        // (i is mobile); shared with the ghost's owner unless the ghost
        // is fixed
        const label g = ghostG[p];
        setPair
        (
            ghostPairData_[p], ghostPairCut_[p], ghostI[p], gRadius[g],
            ghosts.mass()[g], 0, ghosts.fixed()[g], false,
            ghosts.fixed()[g] ? 1 : 0.5
        );
    }


}



bool Foam::demNeighbourLists::valid
(
    const demParticles& particles,
    const scalar localMaxSpeed
)
{
    // Valid while no particle has moved half the skin.  The bound (dt
    // times the largest speed, summed over the substeps) spares computing
    // the displacements until it comes near; it exceeds the displacements
    // by far more than their round-off, so the answer is always that of
    // the displacements.
    const scalar limit = 0.5*skin_;
    bool valid = moveBound_ < 0.999*limit;
    if (!valid)
    {
        scalar maxMove2 = 0;
        const vectorField& x = particles.x();
        forAll(x, i)
        {
            maxMove2 = max(maxMove2, magSqr(x[i] - xBuild_[i]));
        }
        valid = maxMove2 < sqr(limit);
        if (valid)
        {
            moveBound_ = std::sqrt(maxMove2);
        }
    }


    // One reduction (a scalar minimum: MPI's own) for both the largest
    // speed and any invalid list; a second one for the speed in the rare
    // case of a rebuild
    scalar w = valid ? -localMaxSpeed : -VGREAT;
    reduce(w, minOp<scalar>());
    valid = w > -VGREAT;
    if (!valid)
    {
        w = -localMaxSpeed;
        reduce(w, minOp<scalar>());
    }
    maxSpeed_ = -w;
    return valid;
}



void Foam::demNeighbourLists::findWallCandidates(const demParticles& particles)
{
    // Within the largest radius plus the force range plus half the skin
    // (and a margin of round-off) of a wall at the build: a superset of the
    // particles pairForces() finds in contact with a wall until the next
    // rebuild.  Only the wall directions: a third of the tests in a channel.
    wallCandidates_.clear();
    forAll(xBuild_, i)
    {
        bool near = false;
        for (const label d : wallDirs_)
        {
            near =
                near
              | (xBuild_[i][d] < wallLo_[d])
              | (xBuild_[i][d] > wallHi_[d]);
        }
        if (near && !particles.fixed()[i])
        {
            wallCandidates_.append(i);
        }
    }
}



void Foam::demNeighbourLists::findCandidates
(
    const demParticles& particles,
    const demGhosts& ghosts,
    const scalar reach
)
{
    // Raw views: the jobs' pointers stored below could alias the fields'
    // own data pointers, which the compiler would reload every pair
    const vector* const x = particles.x().cdata();
    const vector* const U = particles.U().cdata();
    const dem::contactState* const cs = particles.cs().cdata();
    const sortKey* const key = particles.key().cdata();
    const vector* const gX = ghosts.x().cdata();
    const vector* const gU = ghosts.Uh().cdata();
    const dem::contactState* const gCs = ghosts.cs().cdata();
    const pairData* const pd = pairData_.cdata();
    const pairData* const gPd = ghostPairData_.cdata();

    // A test of squared distances without branches, with a margin of
    // round-off over the exact test of contact (in pairCut_)
    const label nGhostPairs = ghostPairG_.size();
    ghostCandidates_.setSize(nGhostPairs);
    label nGc = 0;
    for (label p = 0; p < nGhostPairs; ++p)
    {
        ghostCandidates_[nGc] = p;
        nGc +=
            magSqr(gX[ghostPairG_[p]] - x[ghostPairI_[p]])
          < sqr(ghostPairCut_[p] + reach);
    }
    ghostCandidates_.setSize(nGc);

    const label nPairs = pairJ_.size();
    candidates_.setSize(nPairs);
    label nc = 0;
    for (label p = 0; p < nPairs; ++p)
    {
        candidates_[nc] = p;
        nc += magSqr(x[pairJ_[p]] - x[pairI_[p]]) < sqr(pairCut_[p] + reach);
    }
    candidates_.setSize(nc);

    // Both merged in the order of the pairs' keys
    jobs_.clear();
    jobs_.setCapacity(max(jobs_.capacity(), nc + nGc));
    auto ghostJob = [&](const label p)
    {
        const label g = ghostPairG_[p];
        jobs_.append({gX + g, gU + g, gCs + g, gPd + p, ghostPairI_[p], -1});
    };
    label gNext = 0;
    for (const label p : candidates_)
    {
        const sortKey a = key[pairI_[p]];
        while
        (
            gNext < nGc
         && (
                ghostPairKeyMin_[ghostCandidates_[gNext]] < a
             || (
                    ghostPairKeyMin_[ghostCandidates_[gNext]] == a
                 && ghostPairKeyMax_[ghostCandidates_[gNext]] < key[pairJ_[p]]
                )
            )
        )
        {
            ghostJob(ghostCandidates_[gNext++]);
        }
        const label j = pairJ_[p];
        jobs_.append({x + j, U + j, cs + j, pd + p, pairI_[p], j});
    }
    while (gNext < nGc)
    {
        ghostJob(ghostCandidates_[gNext++]);
    }
    candidatesFound_ = true;
    candidateMove_ = 0;
}


// ************************************************************************* //
