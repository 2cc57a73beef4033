// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::lowStorageRK3

Description
    Coefficients of the low-storage three-stage Runge-Kutta scheme of
    Rai & Moin (1991) as used by Uhlmann (2005): for stage k the explicit
    convection enters with gamma_k N(u^{k-1}) + zeta_k N(u^{k-2}), and the
    viscous, pressure and driving terms with 2 alpha_k, where
    alpha_k = (gamma_k + zeta_k)/2 and the 2 alpha_k sum to one per step.

Usage
    \verbatim
    for (label k = 0; k < lowStorageRK3::nStages; ++k)
    {
        const scalar dtk = 2*lowStorageRK3::alpha[k]*dt;
        ...
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef lowStorageRK3_H
#define lowStorageRK3_H

#include "scalar.H"
#include "label.H"

namespace Foam
{

struct lowStorageRK3
{
    static constexpr label nStages = 3;
    static constexpr scalar gamma[3] = {8.0/15.0, 5.0/12.0, 3.0/4.0};
    static constexpr scalar zeta[3] = {0.0, -17.0/60.0, -5.0/12.0};
    static constexpr scalar alpha[3] = {4.0/15.0, 1.0/15.0, 1.0/6.0};
};

} // End namespace Foam

#endif

// ************************************************************************* //
