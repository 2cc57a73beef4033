// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demNeighbourLists

Description
    The neighbour lists of a demCloud and the order of its contact sums.

    The cutoff (the reach of the ghosts and the smallest cell of the key
    grid) is the largest diameter + Delta_c + skin, skin = a tenth of the
    largest diameter.  build() finds the pairs closer than Delta_c + skin
    in the cells of the key grid (demKeyGrid, the particles sorted by
    cell): each owned pair once, from the particle in the smaller cell, in
    key order as found; ghost pairs from the ghost's side, then sorted by
    key.

    The lists stay valid while no particle has moved half the skin since
    the build (valid(): the sum over the substeps of dt times the largest
    speed bounds the displacements, which are computed only when the bound
    comes near).  Each substep, jobs() gives the candidates: the pairs
    within reach of contact plus a margin (a tenth of the skin) plus the
    substep's slack, found by a branch-free test of squared distances and
    kept until the relative displacements may have used up the margin,
    merged in the order of the pairs' keys.  The wall candidates (within
    reach of a wall before the next rebuild) are found at the build.

Usage
    \verbatim
    demNeighbourLists lists(lo, hi, periodic, wallDirs);
    lists.setup(dMax, law.range(), exchange);   // skin, cutoff, wall reach
    keys.setup(lists.cutoff(), boxLo, boxHi);   // demKeyGrid
    keys.sort(particles, kept);                 // keys, storage order
    lists.build(particles, ghosts, keys, law);
    lists.rebuilt(particles);                   // positions at the build
    // every substep:
    if (!lists.valid(particles, maxSpeed)) { ... rebuild ... }
    contacts.evaluate
    (
        law, particles, lists.jobs(particles, ghosts, dt),
        lists.wallCandidates(), dt, diagnose
    );
    lists.moved(dt*maxSpeed);                   // after a drift
    \endverbatim

SourceFiles
    demNeighbourLists.C

\*---------------------------------------------------------------------------*/

#ifndef demNeighbourLists_H
#define demNeighbourLists_H

#include "demParticles.H"
#include "demGhosts.H"
#include "demKeyGrid.H"
#include "DynamicField.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactModel;

class demNeighbourLists
{
public:

    typedef dem::sortKey sortKey;
    typedef dem::pairData pairData;
    typedef dem::contactJob contactJob;


private:

    // Private data

        //- The domain, its periodic directions and its walls
        const point lo_;
        const point hi_;
        const FixedList<bool, 3> periodic_;
        const labelList wallDirs_;

        //- Margin of the lists: a tenth of the largest diameter
        scalar skin_;

        //- Reach of ghosts and smallest size of the key grid's cells:
        //  largest diameter + Delta_c + skin
        scalar cutoff_;

        //- The margin of the candidates: a tenth of the skin
        scalar candidateMargin_;

        //- A particle whose centre lay below wallLo_ or above wallHi_ at
        //  the last rebuild may touch a wall before the next (-inf and inf
        //  in periodic directions)
        vector wallLo_;
        vector wallHi_;

        //- Pairs of owned particles (i < j in storage, which is key
        //  order), each once, in the order of their keys; pairCut_ their
        //  reach of contact r_i + r_j + Delta_c with a margin of round-off
        DynamicList<label> pairI_;
        DynamicList<label> pairJ_;
        DynamicField<scalar> pairCut_;

        //- The rest of each pair's data
        DynamicList<pairData> pairData_;

        //- Pairs of an owned mobile particle and a ghost, in the order of
        //  their keys
        DynamicList<label> ghostPairI_;
        DynamicList<label> ghostPairG_;
        DynamicField<scalar> ghostPairCut_;
        DynamicList<pairData> ghostPairData_;
        DynamicList<sortKey> ghostPairKeyMin_;
        DynamicList<sortKey> ghostPairKeyMax_;

        //- The owned and ghost pairs within reach of contact: within their
        //  cut plus candidateMargin_ plus the last substep's relative
        //  displacement at the search, merged in the order of their keys
        DynamicList<label> candidates_;
        DynamicList<label> ghostCandidates_;
        DynamicList<contactJob> jobs_;

        //- Are the candidates those of the lists (false at a rebuild)?
        bool candidatesFound_;

        //- Bound of the relative displacement of any two particles since
        //  the search (the sum of 2 dt times the largest speed)
        scalar candidateMove_;

        //- Mobile particles that may touch a wall before the next rebuild,
        //  in storage order
        DynamicList<label> wallCandidates_;

        //- Scratch of the build (kept: no allocation)
        labelList order_;

        //- Positions at the build
        vectorField xBuild_;

        //- Bound of the largest displacement since the build (the sum over
        //  the substeps of dt times the largest speed)
        scalar moveBound_;

        //- The largest speed of all particles after the last drift
        //  (valid())
        scalar maxSpeed_;


    // Private Member Functions

        //- Find the wall candidates (wallLo_, wallHi_ at the build)
        void findWallCandidates(const demParticles& particles);

        //- Find the pairs within their cut plus reach now
        void findCandidates
        (
            const demParticles& particles,
            const demGhosts& ghosts,
            const scalar reach
        );


public:

    // Constructors

        //- Construct for the domain [lo, hi]
        demNeighbourLists
        (
            const point& lo,
            const point& hi,
            const FixedList<bool, 3>& periodic,
            const labelUList& wallDirs
        );

        //- No copy construct
        demNeighbourLists(const demNeighbourLists&) = delete;

        //- No copy assignment
        void operator=(const demNeighbourLists&) = delete;


    // Member Functions

        //- Skin, cutoff (required of the exchange) and wall reach for the
        //  largest diameter dMax and the force range
        void setup
        (
            const scalar dMax,
            const scalar range,
            neighbourExchange& exchange
        );

        //- The lists of the owned particles (sorted by keys) and the
        //  ghosts
        void build
        (
            const demParticles& particles,
            const demGhosts& ghosts,
            const demKeyGrid& keys,
            const contactModel& law
        );

        //- After a build (and the ghosts kept): the positions at the
        //  build, the wall candidates; candidates searched anew
        void rebuilt(const demParticles& particles);

        //- Has no particle moved more than half the skin since the build?
        //  (Collective; also sets the largest speed of all from this
        //  processor's localMaxSpeed)
        bool valid(const demParticles& particles, const scalar localMaxSpeed);

        //- The candidate pairs of the substep dt just drifted, in the
        //  order of their keys (searched again when needed)
        const UList<contactJob>& jobs
        (
            const demParticles& particles,
            const demGhosts& ghosts,
            const scalar dt
        );

        //- Add to the bound of the displacements since the build
        void moved(const scalar d)
        {
            moveBound_ += d;
        }


        // Access

            scalar skin() const
            {
                return skin_;
            }

            scalar cutoff() const
            {
                return cutoff_;
            }

            scalar moveBound() const
            {
                return moveBound_;
            }

            //- The pairs of owned particles (i < j, at least one mobile)
            const DynamicList<label>& pairI() const
            {
                return pairI_;
            }

            const DynamicList<label>& pairJ() const
            {
                return pairJ_;
            }

            //- The pairs of an owned mobile particle and a ghost
            const DynamicList<label>& ghostPairI() const
            {
                return ghostPairI_;
            }

            const DynamicList<label>& ghostPairG() const
            {
                return ghostPairG_;
            }

            //- The ghost of each ghost pair (demGhosts::keepUsed renumbers)
            DynamicList<label>& ghostPairG()
            {
                return ghostPairG_;
            }

            const DynamicList<label>& wallCandidates() const
            {
                return wallCandidates_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
