// SPDX-License-Identifier: GPL-3.0-or-later
// Projection of the stage: the flux interpolated from u*, a
// constant-coefficient Poisson equation for the increment psi, the flux made
// divergence-free with the face gradient of psi, and the cell velocity
// corrected with the cell gradient (on a uniform grid the reconstruction of
// the face corrections).  A Rhie-Chow-like exchange of the old pressure
// gradient would add an error of order deltaT h^2 and make the scheme first
// order in time.

if (cartesianOperators)
{
    cartesianOps->fluxAndDivergence(U, dtk);
    timers.stop(fluxAndDivergenceTime);

    cartesianOps->solvePressure(psi, pRefCell);
    timers.stop(poissonSolveTime);

    cartesianOps->correct
    (
        U, p, psi, phi, dtk, stage == lowStorageRK3::nStages - 1
    );

    Info<< "continuity: stage " << stage + 1 << " max|div(phi)|*deltaT before "
        << cartesianOps->maxDivBefore()*dt << " after "
        << cartesianOps->maxDivAfter()*dt << endl;
}
else
{
    surfaceScalarField phiStar("phiStar", fvc::flux(U));
    const volScalarField divPhiStar(fvc::div(phiStar));

    // A zero initial guess keeps a restarted run identical to a continued one
    psi = dimensionedScalar(psi.dimensions(), Zero);

    fvScalarMatrix psiEqn(fvm::laplacian(psi) == divPhiStar/deltaTk);
    psiEqn.setReference(pRefCell, 0);
    timers.stop(fluxAndDivergenceTime);

    psiEqn.solve(mesh.solver(p.name()));
    timers.stop(poissonSolveTime);

    phi = phiStar - deltaTk*psiEqn.flux();

    U -= deltaTk*fvc::grad(psi);
    U.correctBoundaryConditions();

    p += psi;
    p.correctBoundaryConditions();

    Info<< "continuity: stage " << stage + 1 << " max|div(phi)|*deltaT before "
        << gMax(mag(divPhiStar)().primitiveField())*dt
        << " after "
        << gMax(mag(fvc::div(phi))().primitiveField())*dt << endl;
}
timers.stop(correctionsTime);
