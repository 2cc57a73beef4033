// Stage momentum step: explicit terms of u^{k-1}, forcing, viscous update

if (stage == 0)
{
    #include "timeOutsideStages.H"
}

const scalar alphak = lowStorageRK3::alpha[stage];
const dimensionedScalar dt(runTime.deltaT());
const dimensionedScalar dtk(2*alphak*dt);

// Explicit right-hand side R(u^{k-1}): convection, and with explicit viscous
// terms also diffusion, both with the Runge-Kutta weights gamma and zeta
// (third order; stable for dt nu sum(1/h^2) up to about 0.6)
const volVectorField R
(
    crankNicolson
  ? volVectorField(-fvc::div(phi, U))
  : volVectorField(nu*fvc::laplacian(U) - fvc::div(phi, U))
);

// Explicit terms but the pressure gradient, which is applied after the
// viscous solve: the Helmholtz operator never acts on grad(p) (that
// feedback made the wall-normal mean velocity unstable), and p needs no
// -alpha dt nu lap(psi) correction (Brown, Cortez & Minion 2001).
const volVectorField explicitTerms
(
    lowStorageRK3::gamma[stage]*R
  + lowStorageRK3::zeta[stage]*Rold
  + 2*alphak*dimensionedVector("gradP", dimAcceleration, driving->value())
);
Rold = R;
section(0);

if (forcing)
{
    // u~ = u + dt (explicit terms + 2 alpha nu lap(u)) - 2 alpha dt grad(p)
    volVectorField Ut(U + dt*explicitTerms - dtk*fvc::grad(p));
    if (crankNicolson)
    {
        Ut += (2*alphak*dt*nu)*fvc::laplacian(U);
    }
    uTilde = Ut.primitiveField();
}
#include "forcing.H"
section(5);

if (crankNicolson)
{
    fvVectorMatrix UEqn
    (
        fvm::Sp(1/dt, U) - fvm::laplacian(alphak*nu, U)
     ==
        U/dt + alphak*nu*fvc::laplacian(U) + explicitTerms + fIbm
    );
    UEqn.solve();
}
else
{
    U += dt*(explicitTerms + fIbm);
}
U -= dtk*fvc::grad(p);
U.correctBoundaryConditions();

driving->correct(U, dtk.value());
section(1);
