// SPDX-License-Identifier: GPL-3.0-or-later
#include "deltaKernel.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(deltaKernel, 0);
    defineRunTimeSelectionTable(deltaKernel, dictionary);
}

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::deltaKernel::weights
(
    const scalar s,
    label& i0,
    scalar w[]
) const
{
    // The cells with |i - s| < halfWidth
    i0 = label(std::floor(s - halfWidth())) + 1;
    const label n = width();
    for (label a = 0; a < n; ++a)
    {
        w[a] = phi(i0 + a - s);
    }
}


// ************************************************************************* //
