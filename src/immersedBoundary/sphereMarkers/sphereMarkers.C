// SPDX-License-Identifier: GPL-3.0-or-later
#include "sphereMarkers.H"
#include "mathematicalConstants.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphereMarkers::sphereMarkers(const scalar R, const scalar h)
:
    radius_(R),
    unit_(count(R, h)),
    dV_(constant::mathematical::pi*h*(12*R*R + h*h)/(3*unit_.size()))
{
    // Fibonacci lattice: equal-area bands in z, the golden angle in azimuth
    const label n = unit_.size();
    const scalar golden = constant::mathematical::pi*(3 - std::sqrt(5.0));
    forAll(unit_, l)
    {
        const scalar z = 1 - (2*l + 1)/scalar(n);
        const scalar rho = std::sqrt(max(1 - z*z, scalar(0)));
        const scalar phi = golden*l;
        unit_[l] = vector(rho*std::cos(phi), rho*std::sin(phi), z);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::sphereMarkers::count(const scalar R, const scalar h)
{
    const scalar r = R/h;
    return max
    (
        label(1),
        label(std::round(constant::mathematical::pi/3*(12*r*r + 1)))
    );
}


// ************************************************************************* //
