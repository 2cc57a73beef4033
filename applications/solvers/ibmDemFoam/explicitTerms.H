// SPDX-License-Identifier: GPL-3.0-or-later
// Explicit terms of the stage from u^(k-1): convection, with explicit
// viscous terms also diffusion, with the Runge-Kutta weights gamma and zeta,
// and the driving pressure gradient

// The step dt and the stage's dt_k = 2 alpha_k dt (dimensioned for the
// generic operators)
const scalar alphak = lowStorageRK3::alpha[stage];
const scalar dt = runTime.deltaTValue();
const scalar dtk = 2*alphak*dt;
const dimensionedScalar deltaT(runTime.deltaT());
const dimensionedScalar deltaTk(2*alphak*deltaT);

if (cartesianOperators)
{
    cartesianOps->explicitTerms
    (
        U, phi, driving->value(), nu.value(), stage, dt, crankNicolson
    );
}
else
{
    // Explicit right-hand side R(u^{k-1}) (third order; stable for
    // dt nu sum(1/h^2) up to about 0.6)
    const volVectorField R
    (
        crankNicolson
      ? volVectorField(-fvc::div(phi, U))
      : volVectorField(nu*fvc::laplacian(U) - fvc::div(phi, U))
    );

    // All but the pressure gradient, which is applied after the viscous
    // solve: the Helmholtz operator never acts on grad(p) (that feedback
    // made the wall-normal mean velocity unstable), and p needs no
    // -alpha dt nu lap(psi) correction (Brown, Cortez & Minion 2001)
    explicitTermsPtr() =
        lowStorageRK3::gamma[stage]*R
      + lowStorageRK3::zeta[stage]*Rold
      + 2*alphak*dimensionedVector("gradP", dimAcceleration, driving->value());
    Rold = R;
}
timers.stop(explicitTermsTime);
