// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    bedFunctionObject: once per written time, restart-safe
\*---------------------------------------------------------------------------*/

#include "bedFunctionObject.H"
#include "particleState.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedFunctionObject::bedFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    cloudName_("particles")
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::bedFunctionObject::start()
{
    if (!postProcess && particleState::found(mesh_, cloudName_))
    {
        execute();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bedFunctionObject::execute()
{
    if (record().isNew(time_.value()))
    {
        analyse();
    }
    else
    {
        Info<< type() << ' ' << name() << ": time " << time_.timeName()
            << " already recorded" << endl;
    }
    return true;
}


bool Foam::functionObjects::bedFunctionObject::write()
{
    return true;
}


// ************************************************************************* //
