// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::settleControl

Description
    Stop criterion of a bed settle: the run has settled when the kinetic
    energy of the particles, having risen above the threshold, falls below
    it again:

        E_kin / sum_i(W_i D_i) < kineticEnergyRatio

    (W_i the net weight, D_i the diameter of mobile particle i; a ratio r
    corresponds to velocities of about sqrt(2 r g' D)).  Whether the
    threshold has been passed is saved at write times in
    <time>/uniform/settleProperties, so that a restart stops at the same
    step.  Once settled, the bed, at rest, is written as the particle state
    of time bedTime: the initial state of the case.

Usage
    In constant/<cloudName>Properties:
    \verbatim
    settle
    {
        kineticEnergyRatio  1e-6;   // (0, inf)
        writeBed            yes;    // optional, default yes
        bedTime             0;      // optional, default 0
    }
    \endverbatim
    Without a settle dictionary the run goes on to endTime.

SourceFiles
    settleControl.C

\*---------------------------------------------------------------------------*/

#ifndef settleControl_H
#define settleControl_H

#include "demCloud.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class settleControl
{
    // Private data

        const fvMesh& mesh_;

        //- Is there a criterion?
        bool active_;

        scalar ratio_;
        bool writeBed_;
        scalar bedTime_;

        //- Has the kinetic energy been above the threshold?
        bool armed_;

        //- Has the bed settled (this step)?
        bool settled_;


    // Private Member Functions

        //- Write the armed flag into <time>/uniform
        void writeProperties() const;


public:

    // Constructors

        //- Read the settle dictionary and the saved state
        settleControl(const demCloud& dem, const fvMesh& mesh);


    // Member Functions

        //- After a step: has the bed settled?
        bool settled(const demCloud& dem);

        //- After the step's writes: the flag at write times; once settled
        //  the bed at rest into bedTime
        void write(demCloud& dem, Time& runTime) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
