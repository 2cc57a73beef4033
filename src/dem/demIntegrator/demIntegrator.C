// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demIntegrator: the sums, kicks and drift of velocity Verlet
\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "demIntegratorKicks.H"
#include <cstring>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demIntegrator::demIntegrator()
:
    gEff_(Zero),
    lanes_(0),
    fExtZero_(true),
    tExtZero_(true),
    maxSpeed_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demIntegrator::setWeight(const vector& gEff, const label lanes)
{
    gEff_ = gEff;
    lanes_ = lanes;
}


void Foam::demIntegrator::setExternal(const demParticles& p)
{
    const vectorField& fExt = p.fExt();
    const vectorField& tExt = p.tExt();
    fExtZero_ = true;
    tExtZero_ = true;
    forAll(fExt, i)
    {
        fExtZero_ = fExtZero_ && fExt[i] == vector::zero;
        tExtZero_ = tExtZero_ && tExt[i] == vector::zero;
    }
}


Foam::label Foam::demIntegrator::nSubSteps
(
    const scalar deltaT,
    const scalar perContact,
    const demParticles& p,
    const contactModel& law
)
{
    scalar mMin = GREAT;
    forAll(p.d(), i)
    {
        mMin = min(mMin, p.mass(i));
    }
    reduce(mMin, minOp<scalar>());
    if (mMin == GREAT)
    {
        return 1;
    }
    const scalar Tc = min(law.duration(0.5*mMin), law.duration(mMin));
    return max(label(1), label(std::ceil(deltaT*perContact/Tc)));
}


void Foam::demIntegrator::prescribe
(
    demParticles& p,
    const vector& U,
    const vector& omega,
    const scalar deltaT
)
{
    forAll(p.x(), i)
    {
        if (!p.fixed()[i])
        {
            p.U()[i] = U;
            p.omega()[i] = omega;
            p.cs()[i].Up = p.U()[i];
            p.cs()[i].omegaP = p.omega()[i];
            p.x()[i] += deltaT*p.U()[i];
        }
    }
}


template<Foam::demIntegrator::stage What>
void Foam::demIntegrator::sum
(
    demParticles& p,
    demContacts& contacts,
    const scalar dt
)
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
    const label nWall = contacts.wallP().size();

    // Raw views: the compiler cannot tell the stores to the fields from
    // their own data pointers, and would reload these every particle
    const label n = p.size();
    const bool* __restrict__ fixed = p.fixed().cdata();
    dem::contactState* __restrict__ csP = p.cs().data();
    dem::contactEnd* __restrict__ acc = contacts.acc().data();
    vector* __restrict__ fc = p.fc().data();
    vector* __restrict__ tc = p.tc().data();
    const vector* __restrict__ fExtP = p.fExt().cdata();
    const vector* __restrict__ tExtP = p.tExt().cdata();
    const scalar* __restrict__ invMass = p.invMass().cdata();
    const scalar* __restrict__ invInertia = p.invInertia().cdata();
    vector* __restrict__ UP = p.U().data();
    vector* __restrict__ omegaP = p.omega().data();
    vector* __restrict__ xP = p.x().data();
    const label* __restrict__ wallP = contacts.wallP().cdata();
    const dem::contactEnd* __restrict__ wallEnds = contacts.wallEnds().cdata();
    const vector g = gEff_;

    // One particle
    auto one = [&](const label i)
    {
        dem::contactState& cs = csP[i];
        if (fixed[i])
        {
            if (sum)
            {
                fc[i] = Zero;
                tc[i] = Zero;
            }
            cs = dem::contactState{vector::zero, vector::zero, 0, 0};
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
    #ifdef DEM_LANES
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
                demIntegratorKicks::avx512::kickKickDrift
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
        maxSpeed_ = std::sqrt(maxSpeed2);
    }
}


void Foam::demIntegrator::sum
(
    demParticles& p,
    demContacts& contacts,
    const scalar dt,
    const stage what
)
{
    switch (what)
    {
        case stage::forces:
            sum<stage::forces>(p, contacts, dt);
            break;
        case stage::kick:
            sum<stage::kick>(p, contacts, dt);
            break;
        case stage::kickKickDrift:
            sum<stage::kickKickDrift>(p, contacts, dt);
            break;
        case stage::kickDrift:
            sum<stage::kickDrift>(p, contacts, dt);
            break;
    }
}


// ************************************************************************* //
