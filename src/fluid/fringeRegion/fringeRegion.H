// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::fringeRegion

Description
    A fringe region for periodic boxes (after Nordstroem, Nordin &
    Henningson 1999): in a slab across the streamwise direction the stage's
    predictor is driven to a uniform velocity U, so that what leaves the box
    (a wake) comes back in as a uniform stream: a periodic box with an
    inflow.  The forcing is direct, f = s(x) (U - u~)/dt, with s rising from
    0 to 1 over rampLength (a smooth step, 3 r^2 - 2 r^3), 1 over the middle
    of the slab and falling again.  U should be the bulk velocity the flow
    rate holds (the flow through any cross-section of a periodic box is the
    same).  Without constant/fringeProperties nothing is done.

    An immersed sphere must stay out of the slab: the forcing would drive
    the fluid inside it too.  checkParticles() stops the run with a
    FatalError naming every particle whose kernel support (its radius plus
    the kernel's half-width, 1.5 h for roma3, 2 h for peskin4) reaches the
    slab [start, start + length) (periodic in the direction).

Usage
    constant/fringeProperties:
    \verbatim
    active      yes;
    direction   0;          // the streamwise axis: 0, 1 or 2
    start       6.5;        // where the slab begins [m]
    length      1.5;        // its length [m], (0, box length)
    rampLength  0.5;        // rise and fall [m], (0, length/2]
    U           (1 0 0);    // the velocity the slab drives to [m/s]
    \endverbatim
    In the solver (forcing.H), with the stage's predictor u~:
    \verbatim
    fringeRegion fringe(mesh);
    fringe.clear(fIbm);                 // then the other forcing
    fringe.addForcing(uTilde, fIbm, dt);
    fringe.checkParticles(x, d, id, kernel.halfWidth(), kernel.type());
    \endverbatim

SourceFiles
    fringeRegion.C

\*---------------------------------------------------------------------------*/

#ifndef fringeRegion_H
#define fringeRegion_H

#include "fvMesh.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fringeRegion
{
    // Private data

        IOdictionary dict_;
        bool active_;
        vector U_;

        //- The slab: direction, start, length, the box's origin and length
        //  in the direction, the spacing there
        label dir_;
        scalar start_;
        scalar length_;
        scalar x0_;
        scalar L_;
        scalar h_;

        //- The cells of the slab and their weights s
        labelList cells_;
        scalarField weight_;


public:

    // Constructors

        //- Construct from the mesh, reading constant/fringeProperties if
        //  present (inactive if not)
        explicit fringeRegion(const fvMesh& mesh);


    // Member Functions

        bool active() const
        {
            return active_;
        }

        //- Zero f in the slab's cells (before a stage's forcing)
        void clear(vectorField& f) const;

        //- Add s (U - u~)/dt to f in the slab's cells
        void addForcing
        (
            const vectorField& uTilde,
            vectorField& f,
            const scalar dt
        ) const;

        //- Stop (collective) if the kernel support of a sphere, its radius
        //  plus halfWidth grid spacings, reaches the slab; the spheres'
        //  centres x, diameters d and ids, the kernel's name
        void checkParticles
        (
            const vectorField& x,
            const scalarField& d,
            const labelUList& id,
            const scalar halfWidth,
            const word& kernel
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
