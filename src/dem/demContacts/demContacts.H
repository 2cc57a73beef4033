// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demContacts

Description
    The contact forces of a substep: the candidate pairs (owned pairs once,
    ghost pairs from the owned side, in the order of the pairs' keys) and
    the wall candidates.  Each contact adds its force, torque and damping
    rates to the sums of its mobile owned ends (an owned pair: F on i, -F
    on j, exactly what j would compute): each particle's sum takes its
    partners in the order of their keys, whatever the decomposition.  The
    walls (the domain bounds of non-periodic directions) go to a list of
    their own, in the order of the particles and per particle of the
    walls; demIntegrator adds them after the partners.

    The loop is a template on the law (demContactsTemplates.C).
    evaluate() hands the substep to the law (contactModel::evaluate), which
    runs the loop instantiated for its own class (contactLaw): the law
    inlines into it, and a law with a vector kernel (laneForce) takes the
    pairs eight or four at a time (demContactsKernel, the same bits).  A
    law not derived from contactLaw runs the loop through its virtual
    functions.  The substep that reports diagnostics (contact count,
    largest penetration, elastic energy, limited dashpots) uses the scalar
    loop.

    The dashpots of a pair are scaled by min(1, 0.9/(dt (rate_i +
    rate_j))), normal and tangential separately (the damping limiter, see
    src/dem/README.md).

Usage
    \verbatim
    demContacts contacts(lo, hi, wallDirs);
    contacts.setLaw(law.range(), lanes);            // lanes: 8, 4 or 0
    contacts.clear(particles.size());               // after a list build
    contacts.evaluate(law, particles, jobs, wallCandidates, dt, diagnose);
    contacts.acc()[i];                              // the sums per particle
    \endverbatim

SourceFiles
    demContacts.C
    demContactsTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef demContacts_H
#define demContacts_H

#include "demParticles.H"
#include "point.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactModel;

class demContacts
{
public:

    typedef dem::contactEnd contactEnd;
    typedef dem::contactJob contactJob;
    typedef dem::contactState contactState;
    typedef dem::pairData pairData;


private:

    // Private data

        //- Force range Delta_c
        scalar range_;

        //- Lanes of the vector kernel: 8, 4, 0 (none)
        label lanes_;

        //- The domain bounds; the walls: the non-periodic directions
        const point lo_;
        const point hi_;
        const labelList wallDirs_;

        //- The contacts' sums per owned particle, in the order of the
        //  pairs' keys (reset when summed)
        List<contactEnd> acc_;

        //- Wall contacts of this substep in storage order of their
        //  particles and per particle in the order of the walls: the
        //  particle and its end
        DynamicList<label> wallP_;
        DynamicList<contactEnd> wallEnds_;

        // The substep being evaluated (evaluate)

            const demParticles* particles_;
            const UList<contactJob>* jobs_;
            const labelUList* wallCandidates_;
            scalar dt_;
            bool diagnose_;

        // Diagnostics of the last evaluation with diagnose (this processor)

            scalar nContacts_;
            scalar maxOverlap_;
            scalar elasticEnergy_;

            //- Contacts whose dashpots the damping limiter scaled down
            scalar nLimited_;


public:

    // Constructors

        //- Construct for the domain [lo, hi] with walls normal to wallDirs
        demContacts
        (
            const point& lo,
            const point& hi,
            const labelUList& wallDirs
        );

        //- No copy construct
        demContacts(const demContacts&) = delete;

        //- No copy assignment
        void operator=(const demContacts&) = delete;


    // Member Functions

        //- The force range and the lanes of the vector kernel
        void setLaw(const scalar range, const label lanes);

        //- Zero sums for n particles
        void clear(const label n);

        //- The contacts of the substep dt just drifted (0: no motion
        //  before) through law: their forces, torques and damping rates
        //  in the sums and the wall list; with diagnose also the
        //  diagnostics
        void evaluate
        (
            const contactModel& law,
            const demParticles& particles,
            const UList<contactJob>& jobs,
            const labelUList& wallCandidates,
            const scalar dt,
            const bool diagnose
        );

        //- The loop of evaluate() with the law of class Law (called back
        //  by the law: contactModel::evaluate, contactLaw)
        template<class Law>
        void run(const Law& law);


        // Access

            //- The sums per owned particle (demIntegrator takes and resets
            //  them)
            inline List<contactEnd>& acc();

            //- The wall contacts: particle and end
            inline const DynamicList<label>& wallP() const;
            inline const DynamicList<contactEnd>& wallEnds() const;

            //- Diagnostics of the last evaluation with diagnose
            inline scalar nContacts() const;
            inline scalar maxOverlap() const;
            inline scalar elasticEnergy() const;
            inline scalar nLimited() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demContactsI.H"

#endif

// ************************************************************************* //
