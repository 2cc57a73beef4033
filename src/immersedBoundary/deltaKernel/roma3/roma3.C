// SPDX-License-Identifier: GPL-3.0-or-later
#include "roma3.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace deltaKernels
{
    defineTypeNameAndDebug(roma3, 0);
    addToRunTimeSelectionTable(deltaKernel, roma3, dictionary);
}
}

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::deltaKernels::roma3::phi(const scalar r) const
{
    const scalar a = mag(r);
    if (a <= 0.5)
    {
        return (1 + std::sqrt(1 - 3*a*a))/3;
    }
    if (a < 1.5)
    {
        const scalar b = 1 - a;
        return (5 - 3*a - std::sqrt(max(1 - 3*b*b, scalar(0))))/6;
    }
    return 0;
}


// ************************************************************************* //
