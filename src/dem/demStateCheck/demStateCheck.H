// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demStateCheck

Description
    The checks of a demCloud's particle state, each a FatalError naming
    the particles (per processor, the first ten) and the state's source,
    collective (runGuard: the same verdict on every processor).

    Where the state enters (read or created): every centre finite and
    between the walls (at most a period outside in a periodic direction),
    every diameter in (0, inf), no mobile sphere overlapping a wall
    (centres(), before the rebuild) or another sphere (pairs(), the pairs
    of the neighbour lists after it) by more than the force range
    Delta_c.  After every evolve (evolved(), from the reduced sums of the
    step's report): a non-finite position, velocity or spin, or a contact
    overlapping by more than half the smallest diameter, stops the run
    before anything is written.

Usage
    \verbatim
    demStateCheck check(cloudName, dict.name(), domain, particles, ghosts, lists);
    check.centres(law.range(), source);     // the state as read or created
    // rebuild, then
    check.pairs(law.range(), source, idsAsRead);
    check.setSmallestDiameter();
    // after each evolve, with the reduced energies and deepest overlap
    check.evolved(law.range(), time.timeName(), kinetic, potential, overlap);
    \endverbatim

SourceFiles
    demStateCheck.C

\*---------------------------------------------------------------------------*/

#ifndef demStateCheck_H
#define demStateCheck_H

#include "demDomain.H"
#include "demParticles.H"
#include "demGhosts.H"
#include "demNeighbourLists.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demStateCheck
{
    // Private data

        //- The cloud's name and its dictionary's (for the messages)
        const word cloudName_;
        const fileName dictName_;

        //- The parts of the cloud checked
        const demDomain& domain_;
        const demParticles& particles_;
        const demGhosts& ghosts_;
        const demNeighbourLists& lists_;

        //- The smallest diameter of the state, and the fraction of it a
        //  contact may overlap before the run stops as gone wrong
        scalar dMin_;
        static const scalar maxOverlapFraction_;


    // Private Member Functions

        //- The deepest overlap r_i + r_j - |x_j - x_i| of the pairs of the
        //  lists (at least one of them mobile) at the current positions:
        //  its owned particle i and its partner, owned j >= 0 or ghost g
        //  (j = -1); -GREAT without pairs
        scalar deepestOverlap(label& i, label& j, label& g) const;


public:

    // Constructors

        //- Construct for the parts of a cloud
        demStateCheck
        (
            const word& cloudName,
            const fileName& dictName,
            const demDomain& domain,
            const demParticles& particles,
            const demGhosts& ghosts,
            const demNeighbourLists& lists
        );

        //- No copy construct
        demStateCheck(const demStateCheck&) = delete;

        //- No copy assignment
        void operator=(const demStateCheck&) = delete;


    // Member Functions

        //- Centres finite and within the walls, walls overlapped by at
        //  most the force range (before the rebuild); source names the
        //  state
        void centres(const scalar range, const string& source) const;

        //- No pair overlapping by more than the force range (after the
        //  rebuild); fileId: the ids in the order read
        void pairs
        (
            const scalar range,
            const string& source,
            const labelList& fileId
        ) const;

        //- The smallest diameter of the state (collective)
        void setSmallestDiameter();

        //- After an evolve at time timeName, from the reduced sums: finite
        //  energies, the deepest contact within maxOverlapFraction_ dMin_
        void evolved
        (
            const scalar range,
            const word& timeName,
            const scalar kinetic,
            const scalar potential,
            const scalar overlap
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
