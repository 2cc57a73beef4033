// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::couplingMode

Description
    What a run of ibmDemFoam solves, chosen by one keyword, so that each
    scene carries only what it needs:
      - fluid:    the fluid alone (no particles, no immersed boundaries);
      - dem:      the particles alone (what demFoam does: no fluid);
      - fixedBed: the fluid over the cloud's particles, all held fixed
                  (the spin-up of a bed before its release);
      - coupled:  the fluid, the immersed boundaries and the cloud, whose
                  particles move as the cloud's dictionary says (free,
                  fixed, holdAll or prescribedMotion).
    Switching a case from fixedBed to coupled at a restart releases the bed.

    The immersed boundaries (fixedBed, coupled) need
    constant/immersedBoundaryProperties with active yes; the modes fluid
    and dem do not use them, whatever it says.  Without
    constant/couplingProperties the mode is coupled when the immersed
    boundaries are active and fluid otherwise (the log says which).

Usage
    constant/couplingProperties:
    \verbatim
    mode    coupled;    // fluid, dem, fixedBed or coupled
    \endverbatim
    In a solver:
    \verbatim
    immersedBoundary ibm(mesh);
    const couplingMode coupling(mesh, ibm);
    if (coupling.particles()) { ... }
    \endverbatim

SourceFiles
    couplingMode.C

\*---------------------------------------------------------------------------*/

#ifndef couplingMode_H
#define couplingMode_H

#include "fvMesh.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

class couplingMode
{
public:

    //- What is solved
    enum class mode
    {
        fluid,
        dem,
        fixedBed,
        coupled
    };

    //- Their keywords
    static const Enum<mode> modeNames;


private:

    // Private data

        mode mode_;


public:

    // Constructors

        //- Read constant/couplingProperties if present; check that the
        //  immersed boundaries are active where the mode needs them
        couplingMode(const fvMesh& mesh, const immersedBoundary& ibm);


    // Member Functions

        mode value() const
        {
            return mode_;
        }

        const word& name() const
        {
            return modeNames[mode_];
        }

        //- Is the fluid solved?
        bool fluid() const
        {
            return mode_ != mode::dem;
        }

        //- Are there particles?
        bool particles() const
        {
            return mode_ != mode::fluid;
        }

        //- Do immersed boundaries put the particles into the flow?
        bool immersed() const
        {
            return mode_ == mode::fixedBed || mode_ == mode::coupled;
        }

        //- Are all particles held fixed?
        bool holdAll() const
        {
            return mode_ == mode::fixedBed;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
