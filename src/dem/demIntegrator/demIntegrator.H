// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demIntegrator

Description
    The velocity-Verlet update of a demCloud's owned particles: each mobile
    particle takes its contact sum (the partners' in the order of their
    keys, then its walls': demContacts), and the kicks and the drift of
    the stage follow in the same pass.  The second half kick of a substep
    and the first of the next use the same forces and run in one pass
    (kickKickDrift), eight particles at a time where the AVX-512 kernel
    runs (demIntegratorKicks.H, the same bits).  A drift also finds the
    largest speed, which bounds the displacements (demNeighbourLists).

    The external force and torque are added where any is not zero
    (setExternal()).  nSubSteps() derives the substeps of a step from the
    shortest contact; prescribe() moves the particles at given rates
    instead (a prescribed motion).

Usage
    \verbatim
    demIntegrator verlet;
    verlet.setWeight(gEff, lanes);          // acceleration by the weight
    verlet.setExternal(particles);          // at the start of a step
    verlet.sum(particles, contacts, dt, demIntegrator::stage::kickDrift);
    // per substep: contacts.evaluate(...), then
    verlet.sum(particles, contacts, dt, demIntegrator::stage::kickKickDrift);
    verlet.maxSpeed();                      // after the drift
    \endverbatim

SourceFiles
    demIntegrator.C
    demIntegratorKicks.H

\*---------------------------------------------------------------------------*/

#ifndef demIntegrator_H
#define demIntegrator_H

#include "demParticles.H"
#include "demContacts.H"
#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demIntegrator
{
public:

    //- What sum() does after summing
    enum class stage
    {
        forces,         //!< sum only
        kick,           //!< then the second half kick
        kickKickDrift,  //!< then also the next first half kick, drift
        kickDrift       //!< no sum: half kick with fc, tc, drift
    };


private:

    // Private data

        //- Acceleration by the weight (gravity and buoyancy), the same for
        //  every particle (one density)
        vector gEff_;

        //- Lanes of the vector kernels (8: the AVX-512 kicks)
        label lanes_;

        //- Is every external force, and every external torque, zero?
        bool fExtZero_;
        bool tExtZero_;

        //- The largest speed after the last drift (this processor)
        scalar maxSpeed_;


    // Private Member Functions

        //- sum() of a stage
        template<stage What>
        void sum(demParticles& p, demContacts& contacts, const scalar dt);


public:

    // Constructors

        //- Construct without weight
        demIntegrator();

        //- No copy construct
        demIntegrator(const demIntegrator&) = delete;

        //- No copy assignment
        void operator=(const demIntegrator&) = delete;


    // Member Functions

        //- The acceleration by the weight and the lanes of the kernels
        void setWeight(const vector& gEff, const label lanes);

        //- Note whether the external forces and torques are all zero
        void setExternal(const demParticles& p);

        //- Sum each particle's contacts into fc, tc and its damping rates
        //  (fc, tc only where they are needed later: not before a
        //  kickKickDrift), then the kicks and the drift of the stage
        void sum
        (
            demParticles& p,
            demContacts& contacts,
            const scalar dt,
            const stage what
        );

        //- Substeps for a step of deltaT such that the shortest contact
        //  (two of the lightest particles, or one and a wall) spans at
        //  least perContact substeps (collective)
        static label nSubSteps
        (
            const scalar deltaT,
            const scalar perContact,
            const demParticles& p,
            const contactModel& law
        );

        //- Move and turn the mobile particles at the rates U and omega
        //  over deltaT (a prescribed motion; their contact states too)
        static void prescribe
        (
            demParticles& p,
            const vector& U,
            const vector& omega,
            const scalar deltaT
        );

        //- The largest speed after the last drift (this processor)
        scalar maxSpeed() const
        {
            return maxSpeed_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
