// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::drivingForces::constantPressureGradient

Description
    A fixed uniform force per unit mass (a prescribed mean pressure
    gradient); (0 0 0) for an undriven flow.

Usage
    constant/drivingForceProperties:
    \verbatim
    type            constantPressureGradient;

    constantPressureGradientCoeffs
    {
        gradP           (1e-3 0 0);     // force per unit mass [m/s^2]
    }
    \endverbatim

SourceFiles
    constantPressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef constantPressureGradient_H
#define constantPressureGradient_H

#include "drivingForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace drivingForces
{

class constantPressureGradient
:
    public drivingForce
{
public:

    //- Runtime type information
    TypeName("constantPressureGradient");


    // Constructors

        constantPressureGradient(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~constantPressureGradient() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace drivingForces
} // End namespace Foam

#endif

// ************************************************************************* //
