// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demContacts: the contact loop, a template on the law

    A cheap test already chose the candidates (demNeighbourLists): the pairs
    within reach of contact now or at the substep's start.  For each the
    gap now and at the substep's start decide whether it is in contact; the
    law (inlined for a law class derived from contactLaw) gives the force,
    and the contact adds its ends to the sums of its mobile owned ends.
    With a vector kernel the candidates go in batches of its lanes, their
    sums added lane after lane in the order of the pairs (the rest: the
    scalar contact), the next batch's far ends fetched meanwhile.
\*---------------------------------------------------------------------------*/

#ifndef demContactsTemplates_C
#define demContactsTemplates_C

#include "demContacts.H"
#include "demContactsKernel.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- Largest summed damping rate times substep integrated unscaled
    const Foam::scalar maxDampingNumber = 0.9;

    //- Dashpot scale for a summed damping rate
    inline Foam::scalar dampingScale(const Foam::scalar h)
    {
        return h > maxDampingNumber ? maxDampingNumber/h : 1;
    }

    //- Add the end of a contact on a particle to a sum: force F, torque
    //  r (n x F), damping rates cn/m, 3.5 ct/m when in contact now (else
    //  zero); element by element: no temporary end, whose scalar stores
    //  the vector loads of the sum could not forward from
    inline void addEnd
    (
        Foam::dem::contactEnd& a,
        const Foam::vector& F,
        const Foam::vector& T,
        const bool now,
        const Foam::scalar cn,
        const Foam::scalar ct,
        const Foam::scalar invM
    )
    {
        a.v[0] += F.x();
        a.v[1] += F.y();
        a.v[2] += F.z();
        a.v[3] += T.x();
        a.v[4] += T.y();
        a.v[5] += T.z();
        a.v[6] += now ? cn*invM : 0;
        a.v[7] += now ? 3.5*ct*invM : 0;
    }

    //- The gap at the substep's start from the separation rOld then.
    //  Its value matters only for a contact beginning or ending within the
    //  substep (the surfaces on either side of the force range at the
    //  start and the end); otherwise only its side, which the squared
    //  distance gives without a square root
    inline Foam::scalar oldGap
    (
        const Foam::vector& rOld,
        const Foam::dem::pairData& d,
        const Foam::scalar gap,
        const Foam::scalar range
    )
    {
        const Foam::scalar rs = d.ri + d.rj;
        const bool before = Foam::magSqr(rOld) < Foam::sqr(rs + range);
        if (before != (gap < range))
        {
            const Foam::scalar g = Foam::mag(rOld) - rs;
            // The same side as the squared test (they differ only within
            // round-off of the range)
            return
                before
              ? Foam::min(g, range*(1 - 1e-15))
              : Foam::max(g, range);
        }
        return before ? -range : 2*range;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Law>
void Foam::demContacts::run(const Law& law)
{
    const scalar dt = dt_;
    const bool diagnose = diagnose_;
    const scalar range = range_;
    const vectorField& x = particles_->x();
    const vectorField& U = particles_->U();
    const List<contactState>& cs = particles_->cs();

    if (diagnose)
    {
        nContacts_ = 0;
        maxOverlap_ = 0;
        elasticEnergy_ = 0;
        nLimited_ = 0;
    }

    // A contact: its force F on the first particle, torque and damping
    // rates added to the sums of its mobile owned ends (on j: -F, and
    // n x F unchanged), in the order of the pairs' keys
    auto add = [&]
    (
        const label i,
        const label j,
        const pairData& d,
        const scalar gap,
        const vector& n,
        const vector& F
    )
    {
        const bool now = gap < range;
        const vector G(n ^ F);
        if (d.toI)
        {
            addEnd(acc_[i], F, d.ri*G, now, d.cn, d.ct, d.invMi);
        }
        if (d.toJ)
        {
            addEnd(acc_[j], -F, d.rj*G, now, d.cn, d.ct, d.invMj);
        }
        if (diagnose && now)
        {
            nContacts_ += d.share;
            maxOverlap_ = max(maxOverlap_, range - gap);
            elasticEnergy_ += d.share*law.energy(range - gap);
        }
    };

    // The contact of owned particle i with partner j (-1: a ghost) at
    // xj, Uj, if the surfaces are within the force range now or at the
    // substep's start
    auto contact = [&]
    (
        const label i,
        const label j,
        const vector& xj,
        const vector& Uj,
        const contactState& cj,
        const pairData& d
    )
    {
        const vector r(xj - x[i]);
        const vector rOld(r - dt*(Uj - U[i]));
        const scalar dist = mag(r);
        const scalar gap = dist - (d.ri + d.rj);
        const scalar gapOld = oldGap(rOld, d, gap, range);
        if (gap >= range && gapOld >= range)
        {
            return;
        }
        const contactState& ci = cs[i];
        const vector n((1/dist)*r);
        const scalar sN = dampingScale(dt*(ci.dampN + cj.dampN));
        const scalar sT = dampingScale(dt*(ci.dampT + cj.dampT));
        const vector F
        (
            law.pairForce
            (
                gap,
                gapOld,
                n,
                ci.Up - cj.Up + ((d.ri*ci.omegaP + d.rj*cj.omegaP) ^ n),
                d.mEff,
                d.cn,
                d.ct,
                sN,
                sT
            )
        );
        if (diagnose && gap < range && (sN < 1 || sT < 1))
        {
            nLimited_ += d.share;
        }
        add(i, j, d, gap, n, F);
    };

    typedef demContactsKernel::laneKernel<Law> laneKernel;
    const label nLanes = !diagnose && laneKernel::available ? lanes_ : 0;
    const contactJob* job = jobs_->cdata();
    const label nJobs = jobs_->size();
    label k = 0;
    #ifdef DEM_LANES
    if (nLanes)
    {
        const typename laneKernel::type kernel = laneKernel::select(nLanes);
        const contactEnd* acc = acc_.cdata();
        for (; k + nLanes <= nJobs; k += nLanes)
        {
            for (label l = k + nLanes; l < min(k + 2*nLanes, nJobs); ++l)
            {
                const contactJob& b = job[l];
                __builtin_prefetch(b.xj);
                __builtin_prefetch(b.cj);
                __builtin_prefetch(b.d);
                __builtin_prefetch(acc + max(b.j, label(0)));
            }
            kernel
            (
                law, job + k, x.cdata(), U.cdata(), cs.cdata(), acc_.data(),
                dt, range
            );
        }
    }
    #endif
    for (; k < nJobs; ++k)
    {
        const contactJob& b = job[k];
        contact(b.i, b.j, *b.xj, *b.Uj, *b.cj, *b.d);
    }

    // Walls: the domain bounds of non-periodic directions, in the order
    // of the particles and per particle of the walls
    const scalarField& radius = particles_->radius();
    const scalarField& mass = particles_->masses();
    const scalarField& invMass = particles_->invMass();
    const scalarField& wallCn = particles_->wallCn();
    const scalarField& wallCt = particles_->wallCt();
    wallP_.clear();
    wallEnds_.clear();
    for (const label i : *wallCandidates_)
    {
        const point& xi = x[i];
        const scalar ri = radius[i];
        const contactState& ci = cs[i];
        for (const label d : wallDirs_)
        {
            for (label side = 0; side < 2; ++side)
            {
                const scalar gap =
                    side ? hi_[d] - xi[d] - ri : xi[d] - lo_[d] - ri;
                const scalar gapOld =
                    gap + dt*(side ? U[i][d] : -U[i][d]);
                if (gap >= range && gapOld >= range)
                {
                    continue;
                }
                vector n(Zero);
                n[d] = side ? 1 : -1;
                const scalar sN = dampingScale(dt*ci.dampN);
                const scalar sT = dampingScale(dt*ci.dampT);
                const vector F
                (
                    law.pairForce
                    (
                        gap,
                        gapOld,
                        n,
                        ci.Up + ((ri*ci.omegaP) ^ n),
                        mass[i],
                        wallCn[i],
                        wallCt[i],
                        sN,
                        sT
                    )
                );
                const bool now = gap < range;
                if (diagnose && now && (sN < 1 || sT < 1))
                {
                    nLimited_ += 1;
                }
                wallP_.append(i);
                wallEnds_.append(contactEnd{});
                addEnd
                (
                    wallEnds_.last(), F, ri*(n ^ F), now, wallCn[i],
                    wallCt[i], invMass[i]
                );
                if (diagnose && now)
                {
                    nContacts_ += 1;
                    maxOverlap_ = max(maxOverlap_, range - gap);
                    elasticEnergy_ += law.energy(range - gap);
                }
            }
        }
    }
}


#endif

// ************************************************************************* //
