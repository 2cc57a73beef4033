// SPDX-License-Identifier: GPL-3.0-or-later
#include "peskin4.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace deltaKernels
{
    defineTypeNameAndDebug(peskin4, 0);
    addToRunTimeSelectionTable(deltaKernel, peskin4, dictionary);
}
}

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::deltaKernels::peskin4::phi(const scalar r) const
{
    const scalar a = mag(r);
    if (a <= 1)
    {
        return (3 - 2*a + std::sqrt(1 + 4*a - 4*a*a))/8;
    }
    if (a < 2)
    {
        return (5 - 2*a - std::sqrt(max(-7 + 12*a - 4*a*a, scalar(0))))/8;
    }
    return 0;
}


// ************************************************************************* //
