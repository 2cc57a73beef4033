/*---------------------------------------------------------------------------*\
    contactModel: base of the soft-sphere contact laws
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "checkedInput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModel::contactModel
(
    const dictionary& coeffs,
    const reference& ref
)
:
    coeffs_(coeffs),
    range_
    (
        checkedInput::getOrDefault<scalar>
        (
            coeffs, "forceRange", ref.spacing, 0, checkedInput::inf, true
        )
    )
{}


// ************************************************************************* //
