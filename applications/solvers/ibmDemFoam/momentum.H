// SPDX-License-Identifier: GPL-3.0-or-later
// Momentum step of the stage: the explicit terms and the forcing, the
// viscous terms (Crank-Nicolson: a Helmholtz solve per component) and the
// old pressure gradient

if (cartesianOperators)
{
    cartesianOps->solveMomentum
    (
        U, p, fIbm, forcing, nu.value(), stage, dt, crankNicolson
    );
}
else
{
    const volVectorField& explicitTerms = explicitTermsPtr();
    if (crankNicolson)
    {
        fvVectorMatrix UEqn
        (
            fvm::Sp(1/deltaT, U) - fvm::laplacian(alphak*nu, U)
         ==
            U/deltaT + alphak*nu*fvc::laplacian(U) + explicitTerms + fIbm
        );
        UEqn.solve();
    }
    else
    {
        U += deltaT*(explicitTerms + fIbm);
    }
    U -= deltaTk*fvc::grad(p);
    U.correctBoundaryConditions();
}

driving->correct(U, dtk);
timers.stop(momentumTime);
