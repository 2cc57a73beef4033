// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    contactModel: base of the soft-sphere contact laws
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "checkedInput.H"
#include "demContacts.H"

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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactModel::evaluate(demContacts& contacts) const
{
    contacts.run(*this);
}


// ************************************************************************* //
