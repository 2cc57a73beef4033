/*---------------------------------------------------------------------------*\
Description
    Reading of bounded dictionary entries: a value outside its range stops
    with a FatalIOError that names the dictionary, the keyword and the
    allowed range.

Usage
    \verbatim
    const scalar maxCo = checkedInput::get<scalar>(dict, "maxCo", 0, 1.7);
    const label n = checkedInput::getOrDefault<label>(dict, "n", 10, 1, 1000);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef checkedInput_H
#define checkedInput_H

#include "dictionary.H"
#include <sstream>

namespace Foam
{
namespace checkedInput
{

//- Stop unless lo <= value <= hi (open at lo when openLo)
template<class T>
void checkRange
(
    const dictionary& dict,
    const word& key,
    const T& value,
    const T& lo,
    const T& hi,
    const bool openLo = false
)
{
    if (value > hi || value < lo || (openLo && value == lo))
    {
        // Plain precision: the case may have raised the global one
        std::ostringstream range;
        range << "is " << value << "; allowed range is "
            << (openLo ? "(" : "[") << lo << ", " << hi << "]";

        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' in dictionary " << dict.name()
            << " " << range.str().c_str() << exit(FatalIOError);
    }
}


//- Mandatory entry within [lo, hi] (or (lo, hi] when openLo)
template<class T>
T get
(
    const dictionary& dict,
    const word& key,
    const T& lo,
    const T& hi,
    const bool openLo = false
)
{
    const T value = dict.get<T>(key);
    checkRange(dict, key, value, lo, hi, openLo);
    return value;
}


//- Optional entry within [lo, hi] (or (lo, hi] when openLo)
template<class T>
T getOrDefault
(
    const dictionary& dict,
    const word& key,
    const T& deflt,
    const T& lo,
    const T& hi,
    const bool openLo = false
)
{
    const T value = dict.getOrDefault<T>(key, deflt);
    checkRange(dict, key, value, lo, hi, openLo);
    return value;
}

} // End namespace checkedInput
} // End namespace Foam

#endif

// ************************************************************************* //
