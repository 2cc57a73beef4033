// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demParticles

Description
    The owned particles of a demCloud as a structure of arrays: id,
    diameter, centre, velocity, spin, fixed flag, external force and
    torque, velocity and spin at the start of the last step, the external
    impulses, the contact force and torque carried over between substeps
    and the contact states (predicted velocities, damping rates); and what
    follows from the diameter and the flag (radius, mass, inverse mass and
    inertia, the dashpots against a wall) and the sort keys.

    Reordering (subset) moves every array through kept scratch buffers, so
    that rebuilds do not allocate.  pack() and unpack() carry particles to
    another processor.  demStateFiles reads and writes their state.

Usage
    \verbatim
    demParticles p(rhoP);
    p.create(id, d, x, fixed);      // or demStateFiles::read
    p.setDerived(contactModel);     // radius, mass, wall dashpots
    p.subset(order);                // keep and reorder
    p.x()[i] += dt*p.U()[i];
    \endverbatim

SourceFiles
    demParticles.C
    demParticlesI.H

\*---------------------------------------------------------------------------*/

#ifndef demParticles_H
#define demParticles_H

#include "demTypes.H"
#include "vectorField.H"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactModel;

class demParticles
{
public:

    typedef dem::contactState contactState;
    typedef dem::sortKey sortKey;


private:

    // Private data

        //- Particle density [kg/m^3]
        scalar rhoP_;

        labelList id_;
        scalarField d_;
        vectorField x_;
        //- Velocity; the half-step velocity within a substep
        vectorField U_;
        vectorField omega_;
        boolList fixed_;
        vectorField fExt_;
        vectorField tExt_;
        //- Velocity and spin at the start of the last step
        vectorField Uold_;
        vectorField omegaOld_;
        //- Impulse of the external force and torque since the last
        //  clearExternalImpulse()
        vectorField impulseF_;
        vectorField impulseT_;
        //- Contact force and torque of the last substep
        vectorField fc_;
        vectorField tc_;
        //- Predicted velocities and damping rates
        List<contactState> cs_;

        // Derived from d, fixed and the contact model (setDerived)

            scalarField radius_;
            scalarField mass_;
            //- 1/m and 1/I; zero for fixed particles
            scalarField invMass_;
            scalarField invInertia_;
            //- Dashpot coefficients against a wall
            scalarField wallCn_;
            scalarField wallCt_;

        //- Sort keys (demNeighbourLists::sort)
        List<sortKey> key_;

        //- Reordering scratch, one buffer per type
        List<sortKey> scratchK_;
        List<vector> scratchV_;
        List<scalar> scratchS_;
        List<label> scratchL_;
        List<bool> scratchB_;
        List<contactState> scratchC_;


public:

    // Constructors

        //- Construct empty, for particles of density rhoP
        explicit demParticles(const scalar rhoP = 0);

        //- No copy construct
        demParticles(const demParticles&) = delete;

        //- No copy assignment
        void operator=(const demParticles&) = delete;


    // Member Functions

        // Creation and reordering

            //- Set the density
            void density(const scalar rhoP);

            //- New particles at rest (no contact force, no damping)
            void create
            (
                const labelUList& id,
                const scalarField& d,
                const vectorField& x,
                const boolList& fixed
            );

            //- Size the external forces, impulses and velocities of the
            //  last step where the state did not give them
            void completeState();

            //- Keep the particles listed (in this order); the keys must be
            //  set for all
            void subset(const labelUList& keep);

            //- Radius, mass, inverse mass and inertia, wall dashpots of
            //  the particles from start on
            void setDerived(const contactModel& law, const label start = 0);

            //- Write the particles of idx to a stream (migration)
            void pack(Ostream& os, const labelUList& idx) const;

            //- Append the particles of a stream written by pack()
            void unpack(Istream& is);

            //- Zero the external impulses
            void clearExternalImpulse();


        // Access

            inline label size() const;
            inline scalar rhoP() const;

            //- Mass and moment of inertia from the diameter
            inline scalar mass(const label i) const;
            inline scalar inertia(const label i) const;

            inline const labelList& id() const;
            inline const scalarField& d() const;
            inline const vectorField& x() const;
            inline vectorField& x();
            inline const vectorField& U() const;
            inline vectorField& U();
            inline const vectorField& omega() const;
            inline vectorField& omega();
            inline const boolList& fixed() const;

            //- External force and torque, the cloud's input
            //  (demCloud::externalForce())
            inline const vectorField& fExt() const;
            inline vectorField& fExt();
            inline const vectorField& tExt() const;
            inline vectorField& tExt();

            //- Velocity and spin at the start of the last evolve (a
            //  coupling's virtual mass uses the change over the last stage)
            inline const vectorField& Uold() const;
            inline vectorField& Uold();
            inline const vectorField& omegaOld() const;
            inline vectorField& omegaOld();

            //- Time integral of fExt and tExt since clearExternalImpulse()
            inline const vectorField& impulseF() const;
            inline vectorField& impulseF();
            inline const vectorField& impulseT() const;
            inline vectorField& impulseT();

            inline const vectorField& fc() const;
            inline vectorField& fc();
            inline const vectorField& tc() const;
            inline vectorField& tc();
            inline const List<contactState>& cs() const;
            inline List<contactState>& cs();
            inline const scalarField& radius() const;
            inline const scalarField& masses() const;
            inline const scalarField& invMass() const;
            inline const scalarField& invInertia() const;
            inline const scalarField& wallCn() const;
            inline const scalarField& wallCt() const;
            inline const List<sortKey>& key() const;
            inline List<sortKey>& key();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demParticlesI.H"

#endif

// ************************************************************************* //
