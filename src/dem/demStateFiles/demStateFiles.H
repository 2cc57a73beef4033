// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::demStateFiles

Description
    The state of a demCloud's owned particles (demParticles) in
    <time>/lagrangian/<cloudName>/, at full precision, so that a restart
    continues exactly: an OpenFOAM cloud (positions and coordinates for
    ParaView and foamToVTK) with the fields centre (exact centres; a
    restart reads these), d, U, omega, fixed (0/1), id, Uold and omegaOld
    (at the start of the last evolve), externalForce and externalTorque
    (held over the last stage), and contactForce, contactTorque,
    normalDampingRate and tangentialDampingRate (the substep's
    carry-over).

    Reading checks every field's size and every diameter (in (0, inf)),
    each a FatalError naming the file or the particle.  Uold and omegaOld
    default to U and omega, the external force and torque to zero; the
    carry-over is read only where all four of its fields are there.

Usage
    \verbatim
    demStateFiles files(mesh, "particles");
    bool carryOver;
    if (!files.read(particles, carryOver)) { ... }  // none: create
    files.write(particles, celli);  // particle i in mesh cell celli[i]
    \endverbatim

SourceFiles
    demStateFiles.C

\*---------------------------------------------------------------------------*/

#ifndef demStateFiles_H
#define demStateFiles_H

#include "demParticles.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demStateFiles
{
    // Private data

        const fvMesh& mesh_;

        //- The cloud's name: the folder under <time>/lagrangian
        const word name_;


public:

    // Constructors

        //- Construct for the cloud cloudName of mesh
        demStateFiles(const fvMesh& mesh, const word& cloudName);


    // Member Functions

        //- Replace the particles by the state of the mesh's time; false
        //  (particles untouched) if there is none.  carryOver: were the
        //  substep's carry-over fields (contact force and torque, damping
        //  rates) there?
        bool read(demParticles& particles, bool& carryOver) const;

        //- Write the state into the current time directory, the particle
        //  i in mesh cell celli[i]
        void write
        (
            const demParticles& particles,
            const labelUList& celli
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
