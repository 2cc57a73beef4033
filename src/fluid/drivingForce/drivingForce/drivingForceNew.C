// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    drivingForce: run-time selector
\*---------------------------------------------------------------------------*/

#include "drivingForce.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::drivingForce> Foam::drivingForce::New(const fvMesh& mesh)
{
    IOdictionary dict
    (
        IOobject
        (
            "drivingForceProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    const word modelType(dict.get<word>("type"));

    Info<< "Selecting drivingForce " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown drivingForce type " << modelType
            << " in keyword 'type' of " << dict.name() << nl << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<drivingForce>(cstrIter()(mesh, dict));
}


// ************************************************************************* //
