// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::contactModels::linearSpringDashpot

Description
    The contact law of Kidanemariam & Uhlmann (2014): with penetration
    delta = Delta_c - gap, relative normal velocity u_n = u.n (positive when
    approaching) and tangential relative velocity u_t at the contact point,
    the force on the first body is

        F = -(k_n delta + c_n u_n) n + F_t,
        F_t = -c_t u_t, capped at |F_t| <= mu_c |k_n delta + c_n u_n|.

    The normal force is not clipped when the dashpot pulls at the end of a
    contact, so that a binary collision has restitution eps_d exactly.
    With eps_d given, c_n follows for each pair from its effective mass
    m_eff:

        c_n = -2 ln(eps_d) sqrt(m_eff k_n) / sqrt(pi^2 + ln(eps_d)^2),

    and the contact lasts T_c = pi / sqrt(k_n/m_eff - (c_n/(2 m_eff))^2).
    c_t = c_n unless ct is given.

    The class is final and its force is inline, so that the cloud's contact
    loop, instantiated for it (contactLaw), inlines it (pairForce() with
    the pair's dashpots given); force(), damping() and energy() give the
    same numbers through the virtual interface.  laneForce() is the law
    for the lanes of the vector kernel (demContactsKernel.H): the
    operations of law() in the same order, the cap as a selection of
    lanes.

Usage
    \verbatim
    contactModel    linearSpringDashpot;
    linearSpringDashpotCoeffs
    {
        forceRange  1e-4;   // Delta_c [m], (0, inf); default one grid spacing

        // stiffness: exactly one of
        knByWeight  17000;  // k_n = knByWeight W/D of the largest particle
                            // (W its net weight, submerged if buoyancy on)
     // kn          100;    // k_n [N/m]

        // normal damping: exactly one of
        epsD        0.3;    // dry restitution, (0, 1]
     // cn          0.01;   // c_n [kg/s], [0, inf)

        ct          0.01;   // optional c_t [kg/s], [0, inf); default c_n
        muC         0.4;    // Coulomb friction coefficient, [0, inf)
    }
    \endverbatim

SourceFiles
    linearSpringDashpot.C

\*---------------------------------------------------------------------------*/

#ifndef linearSpringDashpot_H
#define linearSpringDashpot_H

#include "contactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

class linearSpringDashpot final
:
    public contactLaw<linearSpringDashpot>
{
    // Private data

        //- Normal stiffness k_n [N/m]
        scalar kn_;

        //- Dry restitution (0 when cn is given instead)
        scalar epsD_;

        //- Damping ratio c_n/(2 sqrt(m_eff k_n)) from epsD
        scalar xi_;

        //- Normal damping [kg/s] when given in SI; -1 otherwise
        scalar cn_;

        //- Tangential damping [kg/s]; -1: equal to c_n
        scalar ct_;

        //- Coulomb friction coefficient
        scalar muC_;


    // Private Member Functions

        //- Normal damping of a pair of effective mass mEff
        inline scalar cn(const scalar mEff) const
        {
            return cn_ < 0 ? 2*xi_*std::sqrt(mEff*kn_) : cn_;
        }

        //- Tangential damping for normal damping c
        inline scalar ct(const scalar c) const
        {
            return ct_ < 0 ? c : ct_;
        }

        //- The law with the dashpot coefficients c (normal), ct (tangential)
        inline vector law
        (
            const scalar c,
            const scalar ctc,
            const scalar overlap,
            const vector& n,
            const vector& uRel,
            const scalar sn,
            const scalar st
        ) const
        {
            const scalar un = uRel & n;
            const scalar fn = kn_*overlap + sn*c*un;

            vector Ft(-st*ctc*(uRel - un*n));
            const scalar cap = muC_*mag(fn);
            const scalar ft2 = magSqr(Ft);
            if (ft2 > sqr(cap))
            {
                Ft *= cap/std::sqrt(ft2);
            }

            return Ft - fn*n;
        }

        //- The law for one pair with its dashpots computed once
        class pairLaw
        {
            const linearSpringDashpot& model_;
            const scalar cn_;
            const scalar ct_;

        public:

            pairLaw
            (
                const linearSpringDashpot& model,
                const scalar cn,
                const scalar ct
            )
            :
                model_(model),
                cn_(cn),
                ct_(ct)
            {}

            inline vector force
            (
                const scalar overlap,
                const vector& n,
                const vector& uRel,
                const scalar,
                const scalar sn,
                const scalar st
            ) const
            {
                return model_.law(cn_, ct_, overlap, n, uRel, sn, st);
            }
        };


public:

    //- Runtime type information
    TypeName("linearSpringDashpot");

    //- The law has a vector kernel (laneForce)
    static const bool hasLaneForce = true;


    // Constructors

        linearSpringDashpot(const dictionary& coeffs, const reference& ref);


    //- Destructor
    virtual ~linearSpringDashpot() = default;


    // Member Functions

        virtual vector force
        (
            const scalar overlap,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar sn,
            const scalar st
        ) const
        {
            const scalar c = cn(mEff);
            return law(c, ct(c), overlap, n, uRel, sn, st);
        }

        virtual void damping
        (
            const scalar mEff,
            scalar& cn,
            scalar& ct
        ) const
        {
            cn = this->cn(mEff);
            ct = this->ct(cn);
        }

        virtual scalar energy(const scalar overlap) const
        {
            return 0.5*kn_*sqr(overlap);
        }

        virtual scalar duration(const scalar mEff) const;

        virtual void writeInfo(Ostream& os) const;

        //- Normal stiffness [N/m] and friction coefficient
        scalar kn() const
        {
            return kn_;
        }

        scalar muC() const
        {
            return muC_;
        }

        using contactModel::pairForce;

        //- The substep force of a pair with its dashpots cn, ct given
        //  (damping() of mEff: the same number as pairForce()), inline
        inline vector pairForce
        (
            const scalar gap,
            const scalar gapOld,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar cn,
            const scalar ct,
            const scalar sn,
            const scalar st
        ) const
        {
            return substepForce
            (
                pairLaw(*this, cn, ct), gap, gapOld, n, uRel, mEff, sn, st
            );
        }

        //- law() for the lanes of Ln (demLanes.H): the dashpots c, ctc,
        //  penetration, normal, relative velocity and dashpot scales of
        //  each lane; inlined into the kernel, which has Ln's instruction
        //  set (the vector arguments have no ABI of their own)
        #pragma GCC diagnostic push
        #pragma GCC diagnostic ignored "-Wpsabi"
        template<class Ln>
        inline void laneForce
        (
            const typename Ln::V& c,
            const typename Ln::V& ctc,
            const typename Ln::V& overlap,
            const typename Ln::V n[3],
            const typename Ln::V uRel[3],
            const typename Ln::V& sn,
            const typename Ln::V& st,
            typename Ln::V F[3]
        ) const
        {
            typedef typename Ln::V V;
            typedef typename Ln::M M;
            const V kn = Ln::dup(kn_);
            const V muC = Ln::dup(muC_);
            const V un = Ln::dot(uRel, n);
            const V fn = Ln::add(Ln::mul(kn, overlap), Ln::mul(Ln::mul(sn, c), un));
            const V s = Ln::mul(Ln::neg(st), ctc);
            V Ft[3];
            for (int k = 0; k < 3; ++k)
            {
                Ft[k] = Ln::mul(s, Ln::sub(uRel[k], Ln::mul(un, n[k])));
            }
            const V cap = Ln::mul(muC, Ln::vabs(fn));
            const V ft2 = Ln::dot(Ft, Ft);
            const M slide = Ln::gt(ft2, Ln::mul(cap, cap));
            if (Ln::bits(slide))
            {
                const V q =
                    Ln::div(cap, Ln::vsqrt(Ln::select(slide, ft2, Ln::dup(1))));
                for (int k = 0; k < 3; ++k)
                {
                    Ft[k] = Ln::select(slide, Ln::mul(Ft[k], q), Ft[k]);
                }
            }
            for (int k = 0; k < 3; ++k)
            {
                F[k] = Ln::sub(Ft[k], Ln::mul(fn, n[k]));
            }
        }
        #pragma GCC diagnostic pop
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

#endif

// ************************************************************************* //
