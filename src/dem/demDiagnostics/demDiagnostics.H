// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demDiagnostics

Description
    The global diagnostics of a demCloud: the energies and sums over all
    particles and contacts (each a reduction), the sums of the summary of a
    step in one pass and two reductions, the log lines at the start and
    after each step, the count of list builds, and the wall time of
    evolve() by part with its report.

Usage
    \verbatim
    demDiagnostics diagnostics(props, particles, contacts);
    diagnostics.printStart(name, restart, time, law, nSub, holdAll);
    diagnostics.rebuilt();                  // at every list build
    diagnostics.startClock();               // in evolve(), then after
    diagnostics.lap(demDiagnostics::part::contacts);    // each part
    scalar overlap;
    const List<scalar> sums(diagnostics.stepSums(overlap));
    diagnostics.print(sums, overlap, nSub, law.range());
    diagnostics.kineticEnergy();
    diagnostics.writeTiming(Info);
    \endverbatim

SourceFiles
    demDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef demDiagnostics_H
#define demDiagnostics_H

#include "demProperties.H"
#include "demParticles.H"
#include "demContacts.H"
#include "FixedList.H"
#include "Time.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demDiagnostics
{
    // Private data

        const demProperties& props_;
        const demParticles& particles_;
        const demContacts& contacts_;

        //- List builds so far
        label nRebuilds_;

        //- Wall time of evolve() on this processor [s]: contacts, sums/
        //  kicks/drift, ghost refresh and list check, rebuilds; and the
        //  particle-substeps done
        FixedList<scalar, 4> wallTime_;
        scalar particleSteps_;

        //- The end of the last lap
        std::chrono::steady_clock::time_point lapEnd_;


public:

    //- The entries of stepSums(): particles, fixed ones, kinetic and
    //  potential energy, net weight times diameter of the mobile ones,
    //  contacts, elastic energy, contacts with limited dashpots
    enum sum
    {
        count, fixedCount, kinetic, potential, weightD, contactCount,
        elastic, limitedCount, nSums
    };


    //- The parts of evolve() timed
    enum class part { contacts, integration, listCheck, rebuilds };


    // Constructors

        //- Construct for the parts of a cloud
        demDiagnostics
        (
            const demProperties& props,
            const demParticles& particles,
            const demContacts& contacts
        );

        //- No copy construct
        demDiagnostics(const demDiagnostics&) = delete;

        //- No copy assignment
        void operator=(const demDiagnostics&) = delete;


    // Member Functions

        // Sums over all processors

            label nParticles() const;
            scalar kineticEnergy() const;

            //- Gravitational potential energy -sum(weight . x) (meaningful
            //  when gravity has no periodic component)
            scalar potentialEnergy() const;
            scalar elasticEnergy() const;

            //- Largest penetration Delta_c - gap over all contacts
            scalar maxOverlap() const;

            //- Sum over mobile particles of net weight times diameter
            scalar weightTimesDiameter() const;

            //- The sums of a step's summary (enum sum) in one pass, and the
            //  largest penetration
            List<scalar> stepSums(scalar& overlap) const;


        // Counters

            //- Count a list build
            void rebuilt()
            {
                ++nRebuilds_;
            }

            label nRebuilds() const
            {
                return nRebuilds_;
            }

            //- Start the clock of the laps
            void startClock()
            {
                lapEnd_ = std::chrono::steady_clock::now();
            }

            //- Add the time since the last lap to a part
            void lap(const part p)
            {
                const std::chrono::steady_clock::time_point t0 = lapEnd_;
                lapEnd_ = std::chrono::steady_clock::now();
                wallTime_[label(p)] +=
                    std::chrono::duration<scalar>(lapEnd_ - t0).count();
            }

            //- Count nSub substeps of the owned particles
            void substepped(const label nSub)
            {
                particleSteps_ += scalar(nSub)*particles_.size();
            }


        // Output

            //- Print the cloud at its start: the particles (read or
            //  created at time), the law, the substeps of a step
            //  (nSub with auto), holding and prescribed motion
            void printStart
            (
                const word& cloudName,
                const bool restart,
                const Time& time,
                const contactModel& law,
                const label nSub,
                const bool holdAll
            ) const;

            //- Print the summary of a step of nSub substeps from its sums
            void print
            (
                const List<scalar>& sums,
                const scalar overlap,
                const label nSub,
                const scalar range
            ) const;

            //- Print the wall time of evolve() so far by part, per
            //  particle-substep (this processor)
            void writeTiming(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
