// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::immersedBodies

Description
    The spheres that the immersed boundaries force on this processor in a
    step (or a stage, for free spheres): the cloud's owned spheres and
    those their owners send to every processor their kernels' support
    reaches, in one order on all processors (the spheres shared with other
    processors first, then by the cell holding the centre, then by id),
    with their marker shapes (one sphereMarkers per diameter) and the
    layout of their markers.

    For a sphere shared by several processors each sends the partial sums
    of its markers' interpolation to the others, which add them in the
    order of the processors: every processor then has the same sums.  The
    messages go to the processors sharing spheres only, sized by those
    spheres' markers, and need no exchange of sizes.  The spheres travel
    through the cloud's neighbourExchange (src/parallel), its reach widened
    to the kernels'.

Usage
    \verbatim
    immersedBodies bodies(mesh);
    bodies.setForcing(retraction, kernel.halfWidth(), dict.name());
    const bool unchanged = bodies.take(cloud, dt);  // each step or stage
    for (const immersedBodies::body& b : bodies)
    {
        const sphereMarkers& m = bodies.shape(b.shape);
        ...                                          // markers b.start ...
    }
    bodies.sendPartialSums(Ui);     // the shared spheres' markers first
    bodies.completePartialSums(Ui); // the sums of all processors
    \endverbatim

SourceFiles
    immersedBodies.C
    immersedBodiesExchange.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBodies_H
#define immersedBodies_H

#include "cartesianGrid.H"
#include "processorBoxes.H"
#include "sphereMarkers.H"
#include "demCloud.H"
#include "PtrList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBodies
{
public:

    //- A sphere as the forcing sees it this step
    struct body
    {
        label id;
        //- Processor owning it; its index in the cloud there (-1: not here)
        label owner;
        label local;
        scalar d;
        point x;
        vector U;
        vector omega;
        //- Does it move under the forces (a free sphere)?
        bool free;
        //- The global cell holding its centre (the order of the bodies)
        int64_t key;
        //- Its markers: shape, first marker, count
        label shape;
        label start;
        label nMarkers;
        //- Processors its kernels reach, and its owner, in increasing
        //  order; where its partial sums are in their buffers
        labelList procs;
        labelList offset;
    };


private:

    // Private data

        const cartesianGrid& grid_;
        const processorBoxes& procBoxes_;

        //- Grid spacing (cubic cells)
        scalar h_;

        //- The forcing's retraction of the markers [h], its kernels'
        //  half-width [h] and its dictionary (for messages)
        scalar retraction_;
        scalar halfWidth_;
        fileName dictName_;

        //- Step size of the step
        scalar dt_;

        //- Marker shapes, one per diameter
        DynamicList<scalar> shapeD_;
        PtrList<sphereMarkers> shapes_;

        //- This step's spheres, in order
        DynamicList<body> bodies_;

        //- Markers of the shared bodies (they come first)
        label nSharedMarkers_;

        // Exchange of partial sums

            //- Bodies shared with each processor, in id order
            labelListList shared_;
            List<scalarList> sendBuf_;
            List<scalarList> recvBuf_;
            label requests_;

        //- Wall time of the waits for other processors' partial sums
        scalar waitTime_;


    // Private Member Functions

        //- Index of the marker shape of diameter d (made when new)
        label shapeOf(const scalar d);

        //- Distance from a body's centre beyond which its kernels touch
        //  no cell centre, in each direction
        scalar supportReach(const body& b) const;

        //- The range of cells the kernels of a sphere may reach this step
        void supportRange
        (
            const body& b,
            labelVector& lo,
            labelVector& hi
        ) const;

        //- Processors the body's kernels reach, and its owner
        void setProcs(body& b) const;

        //- Send the spheres to the processors they reach, through the
        //  cloud's neighbourExchange (widened to the kernels' reach); sort
        void distribute(demCloud& cloud);

        //- Buffers and offsets of the partial sums
        void setExchange();


public:

    // Constructors

        //- No spheres yet
        explicit immersedBodies(const fvMesh& mesh);

        //- No copy construct
        immersedBodies(const immersedBodies&) = delete;

        //- No copy assignment
        void operator=(const immersedBodies&) = delete;


    // Member Functions

        //- The forcing's retraction of the markers and its kernels'
        //  half-width, in cells; the dictionary that sets them
        void setForcing
        (
            const scalar retraction,
            const scalar halfWidth,
            const fileName& dictName
        );

        //- Take the cloud's spheres for a step (or stage) of dt, send them
        //  to the processors their kernels reach and lay out their
        //  markers; true if they are the same spheres at the same places
        //  as the last time, all at rest
        bool take(demCloud& cloud, const scalar dt);


        // Access

            const DynamicList<body>& list() const
            {
                return bodies_;
            }

            label size() const
            {
                return bodies_.size();
            }

            bool empty() const
            {
                return bodies_.empty();
            }

            const body& operator[](const label bi) const
            {
                return bodies_[bi];
            }

            const body& last() const
            {
                return bodies_.last();
            }

            const body* begin() const
            {
                return bodies_.cbegin();
            }

            const body* end() const
            {
                return bodies_.cend();
            }

            //- The markers of shape i
            const sphereMarkers& shape(const label i) const
            {
                return shapes_[i];
            }

            //- Markers of the shared bodies (the first ones)
            label nSharedMarkers() const
            {
                return nSharedMarkers_;
            }

            //- The bodies shared with each processor, in id order (the same
            //  order on both sides)
            const labelListList& shared() const
            {
                return shared_;
            }

            //- Wall time of the waits for other processors' partial sums
            scalar waitTime() const
            {
                return waitTime_;
            }


        // Partial sums of shared bodies

            //- Send the partial sums Ui of the shared bodies' markers (and
            //  post the receives)
            void sendPartialSums(const vectorField& Ui);

            //- Wait for the other processors' sums and complete Ui
            void completePartialSums(vectorField& Ui);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
