// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    bedProfile: bed interface, correlations, wavelength and shift
\*---------------------------------------------------------------------------*/

#include "bedProfile.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Offset of the extremum of the parabola through R(-1), R(0), R(1)
    scalar vertex(const scalar Rm, const scalar R0, const scalar Rp)
    {
        const scalar curv = Rm - 2*R0 + Rp;
        if (curv == 0)
        {
            return 0;
        }
        return max(scalar(-0.5), min(scalar(0.5), 0.5*(Rm - Rp)/curv));
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bedProfile::interfaceHeight
(
    const UList<scalar>& column,
    const scalar y0,
    const scalar dy,
    const scalar threshold
)
{
    const label n = column.size();
    for (label j = n - 1; j >= 0; --j)
    {
        if (column[j] >= threshold)
        {
            const scalar yj = y0 + (j + 0.5)*dy;
            if (j == n - 1)
            {
                return yj;
            }
            return yj
              + dy*(column[j] - threshold)/(column[j] - column[j + 1]);
        }
    }
    return y0;
}


Foam::scalarField Foam::bedProfile::correlation
(
    const UList<scalar>& f,
    const UList<scalar>& g
)
{
    const label n = f.size();
    scalarField R(n, Zero);
    for (label m = 0; m < n; ++m)
    {
        scalar s = 0;
        for (label i = 0; i < n; ++i)
        {
            s += f[i]*g[(i + m) % n];
        }
        R[m] = s/n;
    }
    return R;
}


Foam::scalar Foam::bedProfile::wavelength
(
    const UList<scalar>& R,
    const scalar dx
)
{
    const label n = R.size();
    // Ties (within 1e-6 R(0), e.g. a pure harmonic of L/3) go to the
    // smaller separation
    const scalar tie = 1e-6*mag(R[0]);
    label best = 0;
    for (label m = 1; m <= n/2; ++m)
    {
        if (R[m] < R[best] - tie)
        {
            best = m;
        }
    }
    const scalar off = vertex
    (
        R[(best - 1 + n) % n], R[best], R[(best + 1) % n]
    );
    return 2*(best + off)*dx;
}


Foam::scalar Foam::bedProfile::shift
(
    const UList<scalar>& f,
    const UList<scalar>& g,
    const scalar dx,
    const scalar maxShift
)
{
    const scalarField R(correlation(f, g));
    const label n = R.size();
    label best = 0;
    for (label m = -(n - 1)/2; m <= n/2; ++m)
    {
        if (mag(m*dx) < maxShift && R[(m + n) % n] > R[(best + n) % n])
        {
            best = m;
        }
    }
    const scalar off = vertex
    (
        R[(best - 1 + n) % n], R[(best + n) % n], R[(best + 1 + n) % n]
    );
    return (best + off)*dx;
}


// ************************************************************************* //
