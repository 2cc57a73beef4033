// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Namespace
    Foam::checkedInput

Description
    Strict dictionary reading, shared by the fluid solver and the DEM: a
    keyword not in the allowed list stops instead of being ignored
    (checkKeywords), and a missing or out-of-range value stops with a
    FatalIOError that names the dictionary, the keyword and the allowed
    range.  An infinite bound prints as inf.

Usage
    \verbatim
    checkedInput::checkKeywords(dict, {"rhoP", "rhoF", "g"});
    const scalar rhoP = checkedInput::get<scalar>(dict, "rhoP", 0, checkedInput::inf, true);
    const scalar eps = checkedInput::get<scalar>(dict, "epsD", 0, 1, true);
    const label n = checkedInput::getOrDefault<label>(dict, "seed", 0, 0, labelMax);
    const word which = checkedInput::oneOf(dict, {"kn", "knByWeight"});
    const bool buoyancy = checkedInput::getSwitch(dict, "buoyancy");
    const auto type = checkedInput::getEnum(dict, "operators", operatorNames);
    \endverbatim

SourceFiles
    checkedInput.C

\*---------------------------------------------------------------------------*/

#ifndef checkedInput_H
#define checkedInput_H

#include "dictionary.H"
#include "IOdictionary.H"
#include "wordList.H"
#include "Enum.H"
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace checkedInput
{

//- Unbounded upper limit of a scalar range
const scalar inf = std::numeric_limits<scalar>::infinity();

//- Stop on any keyword of dict not in allowed
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- Whether an optional dictionary (read if present) was read; stop if its
//  file is there but OpenFOAM ignored it (no FoamFile header): a user's
//  settings would otherwise give way to the defaults unseen
bool present(IOdictionary& dict);

//- The one keyword of choices present in dict; stop on none or several
word oneOf(const dictionary& dict, const wordList& choices);

//- Mandatory switch (yes/no, true/false, on/off)
bool getSwitch(const dictionary& dict, const word& key);

//- Optional switch
bool getSwitchOrDefault(const dictionary& dict, const word& key, bool deflt);

//- Text of the range, e.g. "(0, inf)" or "[0, 1]"
template<class T>
std::string rangeText(const T& lo, const T& hi, bool openLo, bool openHi)
{
    std::ostringstream os;
    os  << (openLo ? "(" : "[") << lo << ", ";
    if (hi == std::numeric_limits<T>::max() || hi == inf)
    {
        os  << "inf)";
    }
    else
    {
        os  << hi << (openHi ? ")" : "]");
    }
    return os.str();
}

//- Stop unless value lies in the range
template<class T>
void checkRange
(
    const dictionary& dict,
    const word& key,
    const T& value,
    const T& lo,
    const T& hi,
    const bool openLo = false,
    const bool openHi = false
)
{
    if
    (
        value < lo || value > hi
     || (openLo && value == lo) || (openHi && value == hi)
     || value != value
    )
    {
        std::ostringstream v;
        v << value;
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in dictionary " << dict.name()
            << " is " << v.str().c_str() << "; allowed range is "
            << rangeText(lo, hi, openLo, openHi).c_str()
            << exit(FatalIOError);
    }
}

//- Mandatory entry in the range; a missing one names the range too
template<class T>
T get
(
    const dictionary& dict,
    const word& key,
    const T& lo,
    const T& hi,
    const bool openLo = false,
    const bool openHi = false
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' is missing in dictionary "
            << dict.name() << "; give a value in "
            << rangeText(lo, hi, openLo, openHi).c_str()
            << exit(FatalIOError);
    }
    const T value = dict.get<T>(key, keyType::LITERAL);
    checkRange(dict, key, value, lo, hi, openLo, openHi);
    return value;
}

//- Optional entry in the range
template<class T>
T getOrDefault
(
    const dictionary& dict,
    const word& key,
    const T& deflt,
    const T& lo,
    const T& hi,
    const bool openLo = false,
    const bool openHi = false
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return get<T>(dict, key, lo, hi, openLo, openHi);
}

//- Mandatory word of an Enum; a missing or unknown one lists the allowed
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names
)
{
    const bool found = dict.found(key, keyType::LITERAL);
    const word value = found ? dict.get<word>(key, keyType::LITERAL) : word();
    if (!found || !names.found(value))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in dictionary "
            << dict.name().c_str()
            << (found ? (" is '" + value + "'").c_str() : " is missing")
            << "; allowed values are";
        for (const word& w : names.sortedToc())
        {
            FatalIOError<< ' ' << w.c_str();
        }
        FatalIOError<< exit(FatalIOError);
    }
    return names.get(value);
}

} // End namespace checkedInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
