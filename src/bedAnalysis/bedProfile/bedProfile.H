// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Namespace
    Foam::bedProfile

Description
    The bed interface and its statistics on the streamwise columns of the
    grid (Kidanemariam & Uhlmann 2014, J. Fluid Mech. 750, R2, sections 2.4
    and 3), for periodic profiles of nx equally spaced values:

    - interfaceHeight: h_b = the height where the spanwise-averaged solid
      fraction <phi_p>_z falls to the threshold, searched from the top
      down and interpolated linearly between cell centres (the top cell's
      centre when it exceeds the threshold; the bottom of the domain when no
      cell of the column reaches it);
    - correlation: R(m) = <f(x) g(x + m dx)>_x, m = 0 .. nx - 1;
    - wavelength: lambda_av = 2 x the separation of the global minimum of
      R_h over 0 <= r_x <= L_x/2 (refined by a parabola through the
      minimum and its neighbours; of minima equal to 1e-6 R_h(0), as a
      pure harmonic of L_x/3 has, the one at the smaller separation);
    - shift: the separation |r_x| < maxShift of the maximum of the
      two-time correlation <h'(x, t0) h'(x + r_x, t1)>_x (refined by a
      parabola), which divided by t1 - t0 is the celerity.

Usage
    \verbatim
    const scalar hb = bedProfile::interfaceHeight(column, y0, dy, 0.1);
    const scalarField R(bedProfile::correlation(h1, h1));
    const scalar lambda = bedProfile::wavelength(R, dx);
    const scalar c = bedProfile::shift(h0, h1, dx, 0.5*lambda)/(t1 - t0);
    \endverbatim

SourceFiles
    bedProfile.C

\*---------------------------------------------------------------------------*/

#ifndef bedProfile_H
#define bedProfile_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bedProfile
{

//- Height where the column (cell values from the bottom, first centre at
//  y0 + dy/2) falls to the threshold, from the top down
scalar interfaceHeight
(
    const UList<scalar>& column,
    scalar y0,
    scalar dy,
    scalar threshold
);

//- Periodic correlation <f(x) g(x + m dx)>_x for m = 0 .. n - 1
scalarField correlation(const UList<scalar>& f, const UList<scalar>& g);

//- Twice the separation of the minimum of R over [0, L/2]
scalar wavelength(const UList<scalar>& R, scalar dx);

//- Separation |r| < maxShift maximising <f(x) g(x + r)>_x
scalar shift
(
    const UList<scalar>& f,
    const UList<scalar>& g,
    scalar dx,
    scalar maxShift
);

} // End namespace bedProfile
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
