/*---------------------------------------------------------------------------*\
Namespace
    Foam::demInput

Description
    Strict dictionary reading for the DEM: every keyword of a dictionary
    must be one the reader knows (a misspelled keyword stops instead of
    being ignored), and a missing or out-of-range value stops with a
    FatalIOError that names the dictionary, the keyword and the allowed
    range.  An infinite bound prints as inf.

Usage
    \verbatim
    demInput::checkKeywords(dict, {"rhoP", "rhoF", "g"});
    const scalar rhoP = demInput::get<scalar>(dict, "rhoP", 0, demInput::inf, true);
    const scalar eps = demInput::get<scalar>(dict, "epsD", 0, 1, true);
    const label n = demInput::getOrDefault<label>(dict, "seed", 0, 0, labelMax);
    const word which = demInput::oneOf(dict, {"kn", "knByWeight"});
    const bool buoyancy = demInput::getSwitch(dict, "buoyancy");
    \endverbatim

SourceFiles
    demInput.C

\*---------------------------------------------------------------------------*/

#ifndef demInput_H
#define demInput_H

#include "dictionary.H"
#include "wordList.H"
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demInput
{

//- Unbounded upper limit of a scalar range
const scalar inf = std::numeric_limits<scalar>::infinity();

//- Stop on any keyword of dict not in allowed
void checkKeywords(const dictionary& dict, const wordList& allowed);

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

} // End namespace demInput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
