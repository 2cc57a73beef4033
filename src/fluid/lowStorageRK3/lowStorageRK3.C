// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    lowStorageRK3: out-of-line definitions of the coefficients (C++11/14)
\*---------------------------------------------------------------------------*/

#include "lowStorageRK3.H"

constexpr Foam::label Foam::lowStorageRK3::nStages;
constexpr Foam::scalar Foam::lowStorageRK3::gamma[3];
constexpr Foam::scalar Foam::lowStorageRK3::zeta[3];
constexpr Foam::scalar Foam::lowStorageRK3::alpha[3];

// ************************************************************************* //
