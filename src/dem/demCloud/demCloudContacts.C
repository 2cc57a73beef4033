/*---------------------------------------------------------------------------*\
    demCloud: contact forces between particles and with the walls

    Two passes per substep:

    1. pairForces: the pairs of the neighbour lists (owned pairs once,
       ghost pairs from the owned side) and the wall candidates.  A cheap
       test (squared distances, no branch) drops the pairs out of reach of
       contact now and at the substep's start, with a margin of round-off
       over the exact test; the others go into a batch, the contact model
       evaluates each full batch in one call, and each contact writes its
       force, torque and damping rates on each mobile end to a contact end
       (an owned pair: F on i, -F on j), referenced from the end's slot in
       its particle's row;
    2. sumForces: each mobile particle sums the ends of its row, which lists
       the partners in the order of their keys (ids and periodic images),
       then its walls: the same sums, in the same order, as one particle
       computing each of its contacts itself, whatever the decomposition
       and the storage order.  The kicks and the next drift follow in the
       same pass.
\*---------------------------------------------------------------------------*/

#include "demCloud.H"

namespace
{
    //- Largest summed damping rate times substep integrated unscaled
    const Foam::scalar maxDampingNumber = 0.9;

    //- Dashpot scale for a summed damping rate
    inline Foam::scalar dampingScale(const Foam::scalar h)
    {
        return h > maxDampingNumber ? maxDampingNumber/h : 1;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

inline bool Foam::demCloud::nearWall(const label i, const scalar dt) const
{
    const scalar range = contact_->range();
    const point& xi = x_[i];
    const vector& Ui = U_[i];
    const scalar ri = radius_[i];
    bool near = false;
    for (const label d : wallDirs_)
    {
        const scalar gapLo = xi[d] - lo_[d] - ri;
        const scalar gapHi = hi_[d] - xi[d] - ri;
        near =
            near
          | (gapLo < range) | (gapLo + dt*(-Ui[d]) < range)
          | (gapHi < range) | (gapHi + dt*Ui[d] < range);
    }
    return near;
}


void Foam::demCloud::findWallCandidates(const scalar dt)
{
    wallCandidates_.clear();
    if (wallDirs_.size())
    {
        forAll(x_, i)
        {
            if (!fixed_[i] && nearWall(i, dt))
            {
                wallCandidates_.append(i);
            }
        }
    }
}


void Foam::demCloud::flushPairs()
{
    contactBatch& b = batch_;
    if (!b.size())
    {
        return;
    }
    contact_->evaluate(b);

    const scalar range = contact_->range();
    const scalarField& gap = b.gap();
    const vectorField& n = b.n();
    const vectorField& F = b.F();
    const scalarField& cn = b.cn();
    const scalarField& ct = b.ct();
    const scalarField& energy = b.energy();

    label e = nEnd_;
    for (label c = 0; c < b.size(); ++c)
    {
        const bool now = gap[c] < range;
        const label si = bSlotI_[c];
        const label sj = bSlotJ_[c];
        if (si >= 0)
        {
            endF_[e] = F[c];
            endT_[e] = (bRadiusI_[c]*n[c]) ^ F[c];
            endRateN_[e] = now ? cn[c]*bInvMassI_[c] : 0;
            endRateT_[e] = now ? 3.5*ct[c]*bInvMassI_[c] : 0;
            slotEnd_[si] = e++;
            usedSlots_.append(si);
        }
        if (sj >= 0)
        {
            // From j's side n and F change sign, the lever arm n x F not
            endF_[e] = -F[c];
            endT_[e] = (bRadiusJ_[c]*n[c]) ^ F[c];
            endRateN_[e] = now ? cn[c]*bInvMassJ_[c] : 0;
            endRateT_[e] = now ? 3.5*ct[c]*bInvMassJ_[c] : 0;
            slotEnd_[sj] = e++;
            usedSlots_.append(sj);
        }
        if (now)
        {
            nContacts_ += bShare_[c];
            maxOverlap_ = max(maxOverlap_, range - gap[c]);
            elasticEnergy_ += bShare_[c]*energy[c];
        }
    }
    nEnd_ = e;
    b.clear();
}


void Foam::demCloud::flushWalls()
{
    contactBatch& b = batch_;
    if (!b.size())
    {
        return;
    }
    contact_->evaluate(b);

    const scalar range = contact_->range();
    const scalarField& gap = b.gap();
    const vectorField& n = b.n();
    const vectorField& F = b.F();
    const scalarField& cn = b.cn();
    const scalarField& ct = b.ct();
    const scalarField& energy = b.energy();

    for (label c = 0; c < b.size(); ++c)
    {
        const bool now = gap[c] < range;
        wallP_.append(bParticle_[c]);
        wallF_.append(F[c]);
        wallT_.append((bRadiusI_[c]*n[c]) ^ F[c]);
        wallRateN_.append(now ? cn[c]*bInvMassI_[c] : 0);
        wallRateT_.append(now ? 3.5*ct[c]*bInvMassI_[c] : 0);
        if (now)
        {
            nContacts_ += 1;
            maxOverlap_ = max(maxOverlap_, range - gap[c]);
            elasticEnergy_ += energy[c];
        }
    }
    b.clear();
}


void Foam::demCloud::pairForces(const scalar dt)
{
    const scalar range = contact_->range();

    nContacts_ = 0;
    maxOverlap_ = 0;
    elasticEnergy_ = 0;

    // The damping rates (dampN_, dampT_) are the previous substep's until
    // sumForces
    for (const label s : usedSlots_)
    {
        slotEnd_[s] = 0;
    }
    usedSlots_.clear();
    nEnd_ = 1;
    batch_.clear();
    DynamicList<label>& cand = candidates_;

    // Owned pairs within reach now or at the substep's start (no branch:
    // the test only counts)
    {
        const label nPairs = pairJ_.size();
        cand.setSize(nPairs);
        label nc = 0;
        for (label p = 0; p < nPairs; ++p)
        {
            const label i = pairI_[p];
            const label j = pairJ_[p];
            const vector r(x_[j] - x_[i]);
            const vector rOld(r - dt*(U_[j] - U_[i]));
            cand[nc] = p;
            nc += (magSqr(r) < pairLim2_[p]) | (magSqr(rOld) < pairLim2_[p]);
        }
        cand.setSize(nc);
    }

    // Their contacts, in batches
    for (const label p : cand)
    {
        const label i = pairI_[p];
        const label j = pairJ_[p];
        const vector r(x_[j] - x_[i]);
        const vector rOld(r - dt*(U_[j] - U_[i]));
        const scalar ri = radius_[i];
        const scalar rj = radius_[j];
        const scalar dist = mag(r);
        const scalar gap = dist - (ri + rj);
        const scalar gapOld = mag(rOld) - (ri + rj);
        if (gap >= range && gapOld >= range)
        {
            continue;
        }
        const vector n((1/dist)*r);
        const label c = batch_.append
        (
            gap,
            gapOld,
            n,
            Up_[i] - Up_[j] + ((ri*omegaP_[i] + rj*omegaP_[j]) ^ n),
            pairMEff_[p],
            dampingScale(dt*(dampN_[i] + dampN_[j])),
            dampingScale(dt*(dampT_[i] + dampT_[j]))
        );
        bSlotI_[c] = pairSlotI_[p];
        bSlotJ_[c] = pairSlotJ_[p];
        bRadiusI_[c] = ri;
        bRadiusJ_[c] = rj;
        bInvMassI_[c] = invMass_[i];
        bInvMassJ_[c] = invMass_[j];
        bShare_[c] = 1;
        if (batch_.full())
        {
            flushPairs();
        }
    }

    // Ghost pairs, from the owned side
    {
        const label nPairs = ghostPairG_.size();
        cand.setSize(nPairs);
        label nc = 0;
        for (label p = 0; p < nPairs; ++p)
        {
            const label i = ghostPairI_[p];
            const label g = ghostPairG_[p];
            const vector r(gX_[g] - x_[i]);
            const vector rOld(r - dt*(gUh_[g] - U_[i]));
            cand[nc] = p;
            nc +=
                (magSqr(r) < ghostPairLim2_[p])
              | (magSqr(rOld) < ghostPairLim2_[p]);
        }
        cand.setSize(nc);
    }
    for (const label p : cand)
    {
        const label i = ghostPairI_[p];
        const label g = ghostPairG_[p];
        const vector r(gX_[g] - x_[i]);
        const vector rOld(r - dt*(gUh_[g] - U_[i]));
        const scalar ri = radius_[i];
        const scalar rg = gRadius_[g];
        const scalar dist = mag(r);
        const scalar gap = dist - (ri + rg);
        const scalar gapOld = mag(rOld) - (ri + rg);
        if (gap >= range && gapOld >= range)
        {
            continue;
        }
        const vector n((1/dist)*r);
        const label c = batch_.append
        (
            gap,
            gapOld,
            n,
            Up_[i] - gUp_[g] + ((ri*omegaP_[i] + rg*gOmegaP_[g]) ^ n),
            ghostPairMEff_[p],
            dampingScale(dt*(dampN_[i] + gDampN_[g])),
            dampingScale(dt*(dampT_[i] + gDampT_[g]))
        );
        bSlotI_[c] = ghostPairSlot_[p];
        bSlotJ_[c] = -1;
        bRadiusI_[c] = ri;
        bInvMassI_[c] = invMass_[i];
        // Shared with the ghost's owner unless the ghost is fixed
        bShare_[c] = gFixed_[g] ? 1 : 0.5;
        if (batch_.full())
        {
            flushPairs();
        }
    }
    flushPairs();

    // Walls: the domain bounds of non-periodic directions
    wallP_.clear();
    wallF_.clear();
    wallT_.clear();
    wallRateN_.clear();
    wallRateT_.clear();
    for (const label i : wallCandidates_)
    {
        const point& xi = x_[i];
        const scalar ri = radius_[i];
        for (const label d : wallDirs_)
        {
            for (label side = 0; side < 2; ++side)
            {
                const scalar gap =
                    side ? hi_[d] - xi[d] - ri : xi[d] - lo_[d] - ri;
                const scalar gapOld =
                    gap + dt*(side ? U_[i][d] : -U_[i][d]);
                if (gap >= range && gapOld >= range)
                {
                    continue;
                }
                vector n(Zero);
                n[d] = side ? 1 : -1;
                const label c = batch_.append
                (
                    gap,
                    gapOld,
                    n,
                    Up_[i] + ((ri*omegaP_[i]) ^ n),
                    mass_[i],
                    dampingScale(dt*dampN_[i]),
                    dampingScale(dt*dampT_[i])
                );
                bParticle_[c] = i;
                bRadiusI_[c] = ri;
                bInvMassI_[c] = invMass_[i];
                if (batch_.full())
                {
                    flushWalls();
                }
            }
        }
    }
    flushWalls();
}


inline void Foam::demCloud::kickDrift
(
    const label i,
    const scalar dt,
    const bool twice,
    scalar& maxMove2
)
{
    const scalar h = 0.5*dt;
    const vector dU((h*invMass_[i])*(fc_[i] + fConst_[i]));
    const vector dW
    (
        (h*invInertia_[i])*(tExtZero_ ? tc_[i] : tc_[i] + tExt_[i])
    );
    vector& U = U_[i];
    vector& omega = omega_[i];
    if (twice)
    {
        U += dU;
        omega += dW;
    }
    U += dU;
    omega += dW;
    x_[i] += dt*U;
    Up_[i] = U + dU;
    omegaP_[i] = omega + dW;
    maxMove2 = max(maxMove2, magSqr(x_[i] - xBuild_[i]));
    if (wallDirs_.size() && nearWall(i, dt))
    {
        wallCandidates_.append(i);
    }
}


void Foam::demCloud::kickDrift(const scalar dt)
{
    wallCandidates_.clear();
    scalar maxMove2 = 0;
    forAll(x_, i)
    {
        if (fixed_[i])
        {
            Up_[i] = Zero;
            omegaP_[i] = Zero;
        }
        else
        {
            kickDrift(i, dt, false, maxMove2);
        }
    }
    maxMove2_ = maxMove2;
}


void Foam::demCloud::sumForces(const scalar dt, const label nKick)
{
    if (nKick == 2)
    {
        wallCandidates_.clear();
    }
    const scalar h = 0.5*dt;
    scalar maxMove2 = 0;
    label w = 0;
    const label nWall = wallP_.size();

    forAll(x_, i)
    {
        if (fixed_[i])
        {
            fc_[i] = Zero;
            tc_[i] = Zero;
            dampN_[i] = 0;
            dampT_[i] = 0;
            continue;
        }

        // Partners in the order of their keys (end 0 of the pairs not in
        // contact is zero: adding it leaves the sum as skipping it would),
        // then the walls
        vector F(Zero);
        vector T(Zero);
        scalar rateN = 0;
        scalar rateT = 0;
        for (label s = rowStart_[i]; s < rowStart_[i + 1]; ++s)
        {
            const label e = slotEnd_[s];
            F += endF_[e];
            T += endT_[e];
            rateN += endRateN_[e];
            rateT += endRateT_[e];
        }
        for (; w < nWall && wallP_[w] == i; ++w)
        {
            F += wallF_[w];
            T += wallT_[w];
            rateN += wallRateN_[w];
            rateT += wallRateT_[w];
        }
        fc_[i] = F;
        tc_[i] = T;
        dampN_[i] = rateN;
        dampT_[i] = rateT;

        if (nKick == 1)
        {
            U_[i] += (h*invMass_[i])*(F + fConst_[i]);
            omega_[i] +=
                (h*invInertia_[i])*(tExtZero_ ? T : T + tExt_[i]);
        }
        else if (nKick == 2)
        {
            kickDrift(i, dt, true, maxMove2);
        }
    }
    if (nKick == 2)
    {
        maxMove2_ = maxMove2;
    }
}


void Foam::demCloud::contactForces()
{
    findWallCandidates(0);
    pairForces(0);
    sumForces(0, 0);
}


// ************************************************************************* //
