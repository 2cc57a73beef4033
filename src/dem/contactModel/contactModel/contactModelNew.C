// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    contactModel: run-time selector
\*---------------------------------------------------------------------------*/

#include "contactModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::word Foam::contactModel::modelType(const dictionary& dict)
{
    if (!dict.found("contactModel", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'contactModel' is missing in dictionary "
            << dict.name() << "; valid types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const word type(dict.get<word>("contactModel"));

    if (!dictionaryConstructorTablePtr_->found(type))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown contactModel type " << type
            << " in keyword 'contactModel' of " << dict.name() << nl << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return type;
}


Foam::autoPtr<Foam::contactModel> Foam::contactModel::New
(
    const dictionary& dict,
    const reference& ref
)
{
    const word modelType(contactModel::modelType(dict));

    Info<< "Selecting contactModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    const word coeffsName(modelType + "Coeffs");
    if (!dict.isDict(coeffsName))
    {
        FatalIOErrorInFunction(dict)
            << "Subdictionary '" << coeffsName << "' is missing in "
            << dict.name() << exit(FatalIOError);
    }

    return autoPtr<contactModel>(cstrIter()(dict.subDict(coeffsName), ref));
}


// ************************************************************************* //
