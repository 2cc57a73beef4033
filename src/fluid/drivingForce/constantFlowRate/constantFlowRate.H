// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::drivingForces::constantFlowRate

Description
    Holds the bulk velocity (the volume average over the whole domain,
    fluid and particles) at Ubar exactly.  After each stage's momentum step
    the bulk mismatch e is removed by a uniform shift of U and the force is
    raised by e/stageDt; the projection that follows leaves the bulk
    unchanged on a periodic grid.  At steady state the shift vanishes and
    the force alone balances the wall friction.

Usage
    constant/drivingForceProperties:
    \verbatim
    type            constantFlowRate;

    constantFlowRateCoeffs
    {
        direction       (1 0 0);    // flow direction, normalised
        Ubar            0.1;        // bulk velocity [m/s]
    }
    \endverbatim

SourceFiles
    constantFlowRate.C

\*---------------------------------------------------------------------------*/

#ifndef constantFlowRate_H
#define constantFlowRate_H

#include "drivingForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace drivingForces
{

class constantFlowRate
:
    public drivingForce
{
    // Private data

        //- Unit flow direction
        const vector direction_;

        //- Bulk velocity to hold
        const scalar Ubar_;


public:

    //- Runtime type information
    TypeName("constantFlowRate");


    // Constructors

        constantFlowRate(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~constantFlowRate() = default;


    // Member Functions

        //- Shift U to the target bulk velocity; update the force
        virtual void correct(volVectorField& U, const scalar stageDt);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace drivingForces
} // End namespace Foam

#endif

// ************************************************************************* //
