// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    constantPressureGradient: fixed uniform driving force
\*---------------------------------------------------------------------------*/

#include "constantPressureGradient.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace drivingForces
{
    defineTypeNameAndDebug(constantPressureGradient, 0);
    addToRunTimeSelectionTable
    (
        drivingForce,
        constantPressureGradient,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::drivingForces::constantPressureGradient::constantPressureGradient
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    drivingForce(mesh, dict)
{
    // The dictionary value wins over a restart state: it is prescribed
    gradP_ = coeffs_.get<vector>("gradP");
}


// ************************************************************************* //
