// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demGhosts

Description
    The ghosts of a demCloud and the migration of its particles, over the
    processors' boxes and periodic images of a neighbourExchange and its
    messages to neighbours only (neighbourBuffers).

    Each processor owns the particles whose centres lie in its box of the
    grid (at the last rebuild); migrate() sends the others to their
    owners.  The ghosts are copies of every particle within the cutoff of
    this processor's box: other processors' particles and periodic images
    (this processor's own too).  What a ghost keeps until the next rebuild
    (key, radius, mass, fixed flag) travels at select(); its position,
    velocity and contact state every substep, one message each way to each
    neighbour of a size both sides know since the rebuild (send(), then
    receive(): the messages travel meanwhile).  keepUsed() keeps only the
    ghosts in some pair, here and in their senders' lists.

Usage
    \verbatim
    demGhosts ghosts(grid);
    ghosts.exchange().require(cutoff);
    ghosts.migrate(particles, law);     // particles on their owners
    // sort the kept particles (ghosts.kept()), then
    ghosts.select(particles, cutoff);
    ghosts.update(particles);           // positions, velocities, states
    // pairs with the ghosts, then
    ghosts.keepUsed(ghostPairG);
    ghosts.send(particles); ... ghosts.receive();   // every substep
    \endverbatim

SourceFiles
    demGhosts.C

\*---------------------------------------------------------------------------*/

#ifndef demGhosts_H
#define demGhosts_H

#include "demParticles.H"
#include "cartesianGrid.H"
#include "neighbourExchange.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactModel;

class demGhosts
{
public:

    typedef dem::contactState contactState;
    typedef dem::sortKey sortKey;


private:

    // Private data

        const cartesianGrid& grid_;

        //- Every processor's box and the neighbours within reach of this
        //  one's: the ghosts, the migration and the immersed boundaries'
        //  spheres travel through it
        neighbourExchange exchange_;

        // Fixed until the next rebuild

            DynamicList<sortKey> key_;
            DynamicField<scalar> radius_;
            DynamicField<scalar> mass_;
            DynamicList<bool> fixed_;

        // Refreshed every substep

            DynamicField<vector> x_;
            DynamicField<vector> Uh_;
            DynamicList<contactState> cs_;

        //- Where each processor's ghosts start (this processor's own
        //  periodic images at its own place); size nProcs + 1
        labelList start_;

        //- Particles (and periodic images) sent as ghosts to each
        //  processor, this one included
        labelListList sendIdx_;
        List<List<labelVector>> sendImage_;

        //- Buffers of the refresh, per processor, and the first of its
        //  requests (-1: none pending)
        List<scalarList> sendBuf_;
        List<scalarList> recvBuf_;
        label requests_;

        //- The particles staying here at the migration (and those
        //  arriving), for the sort to keep
        DynamicList<label> kept_;


public:

    // Constructors

        //- Construct on the grid's processor boxes, reach zero
        explicit demGhosts(const cartesianGrid& grid);

        //- No copy construct
        demGhosts(const demGhosts&) = delete;

        //- No copy assignment
        void operator=(const demGhosts&) = delete;


    // Member Functions

        //- Grid cell (i,j,k) holding a point, clamped into the domain
        labelVector cellIjk(const point& p) const;

        //- Processor whose box holds a point
        label ownerOf(const point& p) const;

        //- Send particles to the processors owning their centres; the
        //  particles arriving are appended (their derived values from
        //  law), the leaving ones stay until the sort drops them: kept()
        void migrate(demParticles& p, const contactModel& law);

        //- Choose the ghosts within cutoff of this processor's box;
        //  exchange what they keep until the rebuild (the keys must be set)
        void select(const demParticles& p, const scalar cutoff);

        //- Refresh the ghosts' positions, velocities and contact states:
        //  post the messages (and copy the own periodic images), then wait
        //  for them; or both
        void send(const demParticles& p);
        void receive();
        void update(const demParticles& p);

        //- Keep only the ghosts in ghost pairs (ghostPair: the ghost of
        //  each, renumbered), here and in their senders' lists
        void keepUsed(labelUList& ghostPair);


        // Access

            inline const neighbourExchange& exchange() const;
            inline neighbourExchange& exchange();
            inline const labelUList& kept() const;
            inline label size() const;
            inline const UList<sortKey>& key() const;
            inline const scalarField& radius() const;
            inline const scalarField& mass() const;
            inline const UList<bool>& fixed() const;
            inline const vectorField& x() const;
            inline const vectorField& Uh() const;
            inline const UList<contactState>& cs() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demGhostsI.H"

#endif

// ************************************************************************* //
