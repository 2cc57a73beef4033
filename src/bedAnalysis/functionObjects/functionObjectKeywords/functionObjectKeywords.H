// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Function
    Foam::functionObjectKeywords

Description
    The keywords every function object's dictionary may hold (read by
    functionObjectList and timeControl), to which a bed-analysis function
    object adds its own for checkedInput::checkKeywords.

Usage
    \verbatim
    checkedInput::checkKeywords(dict, functionObjectKeywords({"cloud"}));
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef functionObjectKeywords_H
#define functionObjectKeywords_H

#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline wordList functionObjectKeywords(const wordList& own)
{
    wordList keys
    ({
        "type", "libs", "enabled", "log", "region", "timeStart", "timeEnd",
        "executeControl", "executeInterval", "writeControl", "writeInterval"
    });
    keys.append(own);
    return keys;
}

} // End namespace Foam

#endif

// ************************************************************************* //
