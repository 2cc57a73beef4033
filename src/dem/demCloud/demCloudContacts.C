/*---------------------------------------------------------------------------*\
    demCloud: contact forces between particles and with the walls

    Two passes per substep:

    1. pairForces: the pairs of the neighbour lists (owned pairs once,
       ghost pairs from the owned side), in the order of the pairs' keys
       (the smaller key of the ends, then the larger), and the wall
       candidates.  A cheap test (squared distance, no branch) keeps the
       candidates: the pairs within reach of contact plus a margin (a
       tenth of the skin) plus the substep's slack (over a substep the
       surfaces move apart by at most 2 dt times the largest speed; a
       margin covers round-off).  They serve the following substeps until
       the relative displacements since (bounded likewise) may have used
       up the margin: a pair in contact now or at a substep's start is
       among them.  For the candidates the contact law (inlined for
       linearSpringDashpot: the loop is a template on the law; with
       AVX-512 or AVX2, eight or four pairs at a time in
       demCloudContactKernel.H, to the same bits) gives the force, and each
       contact adds its force, torque and damping rates to the sums of its
       mobile owned ends (an owned pair: F on i, -F on j, exactly what j
       would compute).  In that order each particle's sum takes its partners in
       the order of their keys: the same sums, in the same order, as one
       particle computing each of its contacts itself, whatever the
       decomposition;
    2. sumForces: each mobile particle takes its sum, then adds its walls;
       the kicks and the next drift follow in the same pass.
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "linearSpringDashpot.H"
#include "demCloudContactKernel.H"
#include <cstring>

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
        Foam::demCloud::contactEnd& a,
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
        const Foam::demCloud::pairData& d,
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
            return before ? Foam::min(g, range*(1 - 1e-15)) : Foam::max(g, range);
        }
        return before ? -range : 2*range;
    }

    //- The law's coefficients for the vector kernel: the built-in law only
    inline bool kernelLaw
    (
        const Foam::contactModels::linearSpringDashpot& law,
        Foam::scalar& kn,
        Foam::scalar& muC
    )
    {
        kn = law.kn();
        muC = law.muC();
        return true;
    }

    inline bool kernelLaw
    (
        const Foam::contactModel&,
        Foam::scalar&,
        Foam::scalar&
    )
    {
        return false;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::demCloud::findWallCandidates()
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
        if (near && !fixed_[i])
        {
            wallCandidates_.append(i);
        }
    }
}


void Foam::demCloud::findCandidates(const scalar reach)
{
    // A test of squared distances without branches, with a margin of
    // round-off over the exact test of contact (in pairCut_)
    const label nGhostPairs = ghostPairG_.size();
    ghostCandidates_.setSize(nGhostPairs);
    label nGc = 0;
    for (label p = 0; p < nGhostPairs; ++p)
    {
        ghostCandidates_[nGc] = p;
        nGc +=
            magSqr(gX_[ghostPairG_[p]] - x_[ghostPairI_[p]])
          < sqr(ghostPairCut_[p] + reach);
    }
    ghostCandidates_.setSize(nGc);

    const label nPairs = pairJ_.size();
    candidates_.setSize(nPairs);
    label nc = 0;
    for (label p = 0; p < nPairs; ++p)
    {
        candidates_[nc] = p;
        nc += magSqr(x_[pairJ_[p]] - x_[pairI_[p]]) < sqr(pairCut_[p] + reach);
    }
    candidates_.setSize(nc);

    // Both merged in the order of the pairs' keys
    jobs_.clear();
    jobs_.setCapacity(max(jobs_.capacity(), nc + nGc));
    auto ghostJob = [&](const label p)
    {
        const label g = ghostPairG_[p];
        jobs_.append
        (
            {&gX_[g], &gUh_[g], &gCs_[g], &ghostPairData_[p], ghostPairI_[p], -1}
        );
    };
    label gNext = 0;
    for (const label p : candidates_)
    {
        const sortKey a = key_[pairI_[p]];
        while
        (
            gNext < nGc
         && (
                ghostPairKeyMin_[ghostCandidates_[gNext]] < a
             || (
                    ghostPairKeyMin_[ghostCandidates_[gNext]] == a
                 && ghostPairKeyMax_[ghostCandidates_[gNext]] < key_[pairJ_[p]]
                )
            )
        )
        {
            ghostJob(ghostCandidates_[gNext++]);
        }
        const label j = pairJ_[p];
        jobs_.append({&x_[j], &U_[j], &cs_[j], &pairData_[p], pairI_[p], j});
    }
    while (gNext < nGc)
    {
        ghostJob(ghostCandidates_[gNext++]);
    }
    candidatesFound_ = true;
    candidateMove_ = 0;
}


template<class Law>
void Foam::demCloud::pairForces
(
    const Law& law,
    const scalar dt,
    const bool diagnose
)
{
    const scalar range = contact_->range();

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
        const vector r(xj - x_[i]);
        const vector rOld(r - dt*(Uj - U_[i]));
        const scalar dist = mag(r);
        const scalar gap = dist - (d.ri + d.rj);
        const scalar gapOld = oldGap(rOld, d, gap, range);
        if (gap >= range && gapOld >= range)
        {
            return;
        }
        const contactState& ci = cs_[i];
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

    // The surfaces were at the substep's start at most the relative
    // displacement dt |U_j - U_i| <= 2 dt maxSpeed_ farther from each other
    // than now: a pair within reach then is within that slack now.  The
    // candidates found with a margin more serve until the displacements
    // since may have used it up.
    const scalar slack = 2*dt*maxSpeed_;
    candidateMove_ += slack;
    if (!candidatesFound_ || candidateMove_ > candidateMargin_)
    {
        findCandidates(slack + candidateMargin_);
    }

    // With a vector kernel the candidates go in batches of its lanes, their
    // sums added lane after lane in the order of the pairs (the rest: the
    // scalar contact), the next batch's far ends fetched meanwhile
    scalar kn = 0, muC = 0;
    const label nLanes =
        !diagnose && kernelLaw(law, kn, muC) ? lanes_ : 0;
    const contactJob* job = jobs_.cdata();
    const label nJobs = jobs_.size();
    label k = 0;
    #ifdef DEM_CONTACT_KERNEL
    if (nLanes)
    {
        auto kernel =
            nLanes == 8
          ? demKernel::avx512::contactKernel
          : demKernel::avx2::contactKernel;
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
                job + k, x_.cdata(), U_.cdata(), cs_.cdata(), acc_.data(), dt,
                range, kn, muC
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
    wallP_.clear();
    wallEnds_.clear();
    for (const label i : wallCandidates_)
    {
        const point& xi = x_[i];
        const scalar ri = radius_[i];
        const contactState& ci = cs_[i];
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
                        mass_[i],
                        wallCn_[i],
                        wallCt_[i],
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
                    wallEnds_.last(), F, ri*(n ^ F), now, wallCn_[i],
                    wallCt_[i], invMass_[i]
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


void Foam::demCloud::pairForces(const scalar dt, const bool diagnose)
{
    // The built-in law inlines; any other through its virtual functions
    const contactModels::linearSpringDashpot* lsd =
        dynamic_cast<const contactModels::linearSpringDashpot*>(&contact_());
    if (lsd)
    {
        pairForces(*lsd, dt, diagnose);
    }
    else
    {
        pairForces(*contact_, dt, diagnose);
    }
}


template<Foam::demCloud::stage What>
void Foam::demCloud::sumForces(const scalar dt)
{
    // The stage's steps known at compile time: a loop without their tests
    constexpr bool sum = What != stage::kickDrift;
    constexpr bool kick = What != stage::forces;
    constexpr bool drift =
        What == stage::kickDrift || What == stage::kickKickDrift;
    constexpr bool twice = What == stage::kickKickDrift;
    // fc_ and tc_ are read at the next step's first kick (and written
    // with the state); within a step the sums go straight to the kicks
    constexpr bool store = What == stage::forces || What == stage::kick;
    const bool fExt = !fExtZero_;
    const bool tExt = !tExtZero_;
    const scalar h = 0.5*dt;

    scalar maxSpeed2 = 0;
    label w = 0;
    const label nWall = wallP_.size();

    // Raw views: the compiler cannot tell the stores to the fields from
    // their own data pointers, and would reload these every particle
    const label n = size();
    const bool* __restrict__ fixed = fixed_.cdata();
    contactState* __restrict__ csP = cs_.data();
    contactEnd* __restrict__ acc = acc_.data();
    vector* __restrict__ fc = fc_.data();
    vector* __restrict__ tc = tc_.data();
    const vector* __restrict__ fExtP = fExt_.cdata();
    const vector* __restrict__ tExtP = tExt_.cdata();
    const scalar* __restrict__ invMass = invMass_.cdata();
    const scalar* __restrict__ invInertia = invInertia_.cdata();
    vector* __restrict__ UP = U_.data();
    vector* __restrict__ omegaP = omega_.data();
    vector* __restrict__ xP = x_.data();
    const label* __restrict__ wallP = wallP_.cdata();
    const contactEnd* __restrict__ wallEnds = wallEnds_.cdata();
    const vector g = gEff_;

    // One particle
    auto one = [&](const label i)
    {
        contactState& cs = csP[i];
        if (fixed[i])
        {
            if (sum)
            {
                fc[i] = Zero;
                tc[i] = Zero;
            }
            cs = contactState{vector::zero, vector::zero, 0, 0};
            return;
        }

        vector F;
        vector T;
        if (sum)
        {
            // The partners (summed in the order of their keys), then the
            // walls
            scalar a[8];
            {
                scalar* v = acc[i].v;
                for (label k = 0; k < 8; ++k)
                {
                    a[k] = v[k];
                    v[k] = 0;
                }
            }
            for (; w < nWall && wallP[w] == i; ++w)
            {
                const scalar* v = wallEnds[w].v;
                for (label k = 0; k < 8; ++k)
                {
                    a[k] += v[k];
                }
            }
            F = vector(a[0], a[1], a[2]);
            T = vector(a[3], a[4], a[5]);
            cs.dampN = a[6];
            cs.dampT = a[7];
            if (store)
            {
                fc[i] = F;
                tc[i] = T;
            }
        }
        else
        {
            F = fc[i];
            T = tc[i];
        }
        if (!kick)
        {
            return;
        }

        // Velocity changes of half a substep
        if (fExt)
        {
            F += fExtP[i];
        }
        if (tExt)
        {
            T += tExtP[i];
        }
        const vector dU(h*(invMass[i]*F + g));
        const vector dW((h*invInertia[i])*T);
        vector& U = UP[i];
        vector& omega = omegaP[i];
        U += dU;
        omega += dW;
        if (!drift)
        {
            return;
        }
        if (twice)
        {
            U += dU;
            omega += dW;
        }
        xP[i] += dt*U;
        cs.Up = U + dU;
        cs.omegaP = omega + dW;
        maxSpeed2 = max(maxSpeed2, magSqr(U));
    };

    // Eight mobile particles at once where the AVX-512 kernel runs, the
    // same operations; the others one by one
    label i = 0;
    #ifdef DEM_CONTACT_KERNEL
    if (What == stage::kickKickDrift && lanes_ == 8)
    {
        for (; i + 8 <= n; )
        {
            std::uint64_t anyFixed;
            std::memcpy(&anyFixed, fixed + i, 8);
            if (anyFixed)
            {
                for (const label end = i + 8; i < end; ++i)
                {
                    one(i);
                }
                continue;
            }
            maxSpeed2 = max
            (
                maxSpeed2,
                demKernel::avx512::kickKickDrift
                (
                    i, w, nWall, wallP, wallEnds, acc, csP, UP, omegaP, xP,
                    invMass, invInertia,
                    fExt ? fExtP : nullptr, tExt ? tExtP : nullptr, h, dt, g
                )
            );
            i += 8;
        }
    }
    #endif
    for (; i < n; ++i)
    {
        one(i);
    }

    if (drift)
    {
        localMaxSpeed_ = std::sqrt(maxSpeed2);
        moveBound_ += dt*localMaxSpeed_;
    }
}


void Foam::demCloud::sumForces(const scalar dt, const stage what)
{
    switch (what)
    {
        case stage::forces:
            sumForces<stage::forces>(dt);
            break;
        case stage::kick:
            sumForces<stage::kick>(dt);
            break;
        case stage::kickKickDrift:
            sumForces<stage::kickKickDrift>(dt);
            break;
        case stage::kickDrift:
            sumForces<stage::kickDrift>(dt);
            break;
    }
}


void Foam::demCloud::contactForces()
{
    pairForces(0, true);
    sumForces(0, stage::forces);
}


// ************************************************************************* //
