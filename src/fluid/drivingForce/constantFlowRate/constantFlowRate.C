// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    constantFlowRate: driving force that holds the bulk velocity
\*---------------------------------------------------------------------------*/

#include "constantFlowRate.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace drivingForces
{
    defineTypeNameAndDebug(constantFlowRate, 0);
    addToRunTimeSelectionTable(drivingForce, constantFlowRate, dictionary);
}
}


namespace
{
    Foam::vector unitDirection(const Foam::dictionary& coeffs)
    {
        const Foam::vector d(coeffs.get<Foam::vector>("direction"));
        if (Foam::mag(d) < Foam::VSMALL)
        {
            FatalIOErrorInFunction(coeffs)
                << "Keyword 'direction' in dictionary " << coeffs.name()
                << " is the zero vector; give the flow direction, e.g. (1 0 0)"
                << Foam::exit(Foam::FatalIOError);
        }
        return d/Foam::mag(d);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::drivingForces::constantFlowRate::constantFlowRate
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    drivingForce(mesh, dict),
    direction_(unitDirection(coeffs_)),
    Ubar_(coeffs_.get<scalar>("Ubar"))
{
    Info<< "    holding bulk velocity " << Ubar_ << " along " << direction_
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::drivingForces::constantFlowRate::correct
(
    volVectorField& U,
    const scalar stageDt
)
{
    const scalar e = Ubar_ - (bulkVelocity(U) & direction_);

    U.primitiveFieldRef() += e*direction_;
    U.correctBoundaryConditions();
    gradP_ += (e/stageDt)*direction_;

    drivingForce::correct(U, stageDt);
}


// ************************************************************************* //
