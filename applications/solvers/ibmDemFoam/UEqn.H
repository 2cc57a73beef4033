// Stage momentum step: explicit terms of u^{k-1}, forcing, viscous update

const scalar alphak = lowStorageRK3::alpha[stage];
const dimensionedScalar dt(runTime.deltaT());
const dimensionedScalar dtk(2*alphak*dt);

const volVectorField gradp(fvc::grad(p));
const volVectorField N(fvc::div(phi, U));

// Explicit terms but the pressure gradient, which is applied after the
// viscous solve: the Helmholtz operator then never acts on grad(p), the
// projection sees the same flux in either viscous scheme, and p needs no
// -alpha dt nu lap(psi) correction (Brown, Cortez & Minion 2001).
const volVectorField explicitTerms
(
    (crankNicolson ? alphak : 2*alphak)*nu*fvc::laplacian(U)
  - lowStorageRK3::gamma[stage]*N
  - lowStorageRK3::zeta[stage]*Nold
  + 2*alphak*dimensionedVector("gradP", dimAcceleration, driving->value())
);
Nold = N;

#include "forcing.H"

if (crankNicolson)
{
    fvVectorMatrix UEqn
    (
        fvm::Sp(1/dt, U) - fvm::laplacian(alphak*nu, U)
     ==
        U/dt + explicitTerms + fIbm
    );
    UEqn.solve();
}
else
{
    U += dt*(explicitTerms + fIbm);
}
U -= dtk*gradp;
U.correctBoundaryConditions();

driving->correct(U, dtk.value());
