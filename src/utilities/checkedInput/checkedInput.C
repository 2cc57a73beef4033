// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    checkedInput: strict dictionary reading
\*---------------------------------------------------------------------------*/

#include "checkedInput.H"
#include "FlatOutput.H"
#include "Switch.H"
#include "OSspecific.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::checkedInput::present(IOdictionary& dict)
{
    if (dict.headerOk())
    {
        return true;
    }
    // The processor's own path, and the case's (constant/ of a parallel run)
    const fileName global
    (
        dict.time().globalPath()/dict.instance()/dict.local()/dict.name()
    );
    if (isFile(dict.objectPath()) || isFile(global))
    {
        FatalErrorInFunction
            << dict.instance().c_str() << '/' << dict.name().c_str()
            << " exists but has no FoamFile header, so OpenFOAM does not"
            << " read it. Start it with FoamFile { version 2.0; format"
            << " ascii; class dictionary; object " << dict.name() << "; }"
            << exit(FatalError);
    }
    return false;
}


void Foam::checkedInput::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in dictionary "
                << dict.name() << nl << "    allowed keywords: "
                << flatOutput(allowed) << exit(FatalIOError);
        }
    }
}


Foam::word Foam::checkedInput::oneOf
(
    const dictionary& dict,
    const wordList& choices
)
{
    wordList present;
    for (const word& key : choices)
    {
        if (dict.found(key, keyType::LITERAL))
        {
            present.append(key);
        }
    }
    if (present.size() != 1)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs exactly one of the"
            << " keywords " << flatOutput(choices) << "; it has "
            << flatOutput(present) << exit(FatalIOError);
    }
    return present[0];
}


bool Foam::checkedInput::getSwitch(const dictionary& dict, const word& key)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' is missing in dictionary "
            << dict.name() << "; give yes or no" << exit(FatalIOError);
    }
    const token t(dict.lookup(key, keyType::LITERAL));
    if (!(t.isWord() && Switch(t.wordToken(), true).valid()))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in dictionary " << dict.name()
            << " is " << t.info() << "; allowed: yes or no"
            << exit(FatalIOError);
    }
    return Switch(t.wordToken());
}


bool Foam::checkedInput::getSwitchOrDefault
(
    const dictionary& dict,
    const word& key,
    const bool deflt
)
{
    return dict.found(key, keyType::LITERAL) ? getSwitch(dict, key) : deflt;
}


// ************************************************************************* //
