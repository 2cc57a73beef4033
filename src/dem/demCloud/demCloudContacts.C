/*---------------------------------------------------------------------------*\
    demCloud: contact forces between particles and with the walls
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

void Foam::demCloud::contactForces(const scalar dt)
{
    const contactModel& model = *contact_;
    const scalar range = model.range();
    const scalar pi6 = constant::mathematical::pi/6;

    nContacts_ = 0;
    maxOverlap_ = 0;
    elasticEnergy_ = 0;

    forAll(x_, i)
    {
        fc_[i] = Zero;
        tc_[i] = Zero;
        dampN_[i] = 0;
        dampT_[i] = 0;
        if (fixed_[i])
        {
            continue;
        }
        const point& xi = x_[i];
        const scalar ri = 0.5*d_[i];
        const scalar mi = mass(i);

        // Damping rates of this substep's contacts; the scales use the
        // previous substep's (nbDamp*), known for the partners as well
        scalar rateN = 0;
        scalar rateT = 0;
        scalar cn, ct;

        vector F(Zero);
        vector T(Zero);

        // Partners in contact now or at the start of the substep, in the
        // order of their ids
        for (label k = nbOffset_[i]; k < nbOffset_[i + 1]; ++k)
        {
            const label j = nbPartners_[k];
            const vector r(nbX_[j] - xi);
            const scalar rj = 0.5*nbD_[j];
            const scalar dist = mag(r);
            const scalar gap = dist - ri - rj;
            const scalar gapOld = mag(r - dt*(nbUh_[j] - U_[i])) - ri - rj;
            if (gap >= range && gapOld >= range)
            {
                continue;
            }
            const vector n(r/dist);
            const vector uRel
            (
                Up_[i] - nbUp_[j] + ((ri*omegaP_[i] + rj*nbOmegaP_[j]) ^ n)
            );
            const scalar mj = rhoP_*pi6*pow3(nbD_[j]);
            const scalar mEff = nbFixed_[j] ? mi : mi*mj/(mi + mj);

            const vector Fij
            (
                model.pairForce
                (
                    gap, gapOld, n, uRel, mEff,
                    dampingScale(dt*(nbDampN_[i] + nbDampN_[j])),
                    dampingScale(dt*(nbDampT_[i] + nbDampT_[j]))
                )
            );
            F += Fij;
            T += (ri*n) ^ Fij;

            if (gap < range)
            {
                model.damping(mEff, cn, ct);
                rateN += cn/mi;
                rateT += 3.5*ct/mi;
                // Shared with the partner unless it is fixed
                const scalar share = nbFixed_[j] ? 1 : 0.5;
                nContacts_ += share;
                maxOverlap_ = max(maxOverlap_, range - gap);
                elasticEnergy_ += share*model.energy(range - gap);
            }
        }

        // Walls: the domain bounds of non-periodic directions
        for (direction d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                continue;
            }
            for (label side = 0; side < 2; ++side)
            {
                vector n(Zero);
                n[d] = side ? 1 : -1;
                const scalar gap =
                    side ? hi_[d] - xi[d] - ri : xi[d] - lo_[d] - ri;
                const scalar gapOld = gap + dt*(U_[i] & n);
                if (gap >= range && gapOld >= range)
                {
                    continue;
                }
                const vector uRel(Up_[i] + ((ri*omegaP_[i]) ^ n));
                const vector Fw
                (
                    model.pairForce
                    (
                        gap, gapOld, n, uRel, mi,
                        dampingScale(dt*nbDampN_[i]),
                        dampingScale(dt*nbDampT_[i])
                    )
                );
                F += Fw;
                T += (ri*n) ^ Fw;

                if (gap < range)
                {
                    model.damping(mi, cn, ct);
                    rateN += cn/mi;
                    rateT += 3.5*ct/mi;
                    nContacts_ += 1;
                    maxOverlap_ = max(maxOverlap_, range - gap);
                    elasticEnergy_ += model.energy(range - gap);
                }
            }
        }

        fc_[i] = F;
        tc_[i] = T;
        dampN_[i] = rateN;
        dampT_[i] = rateT;
    }
}


// ************************************************************************* //
