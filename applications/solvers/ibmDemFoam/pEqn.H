// Stage projection: flux of u* with the old pressure gradient exchanged for
// its face form (no checkerboard), a constant-coefficient Poisson equation
// for the increment psi, then flux, velocity and pressure corrections.
{
    surfaceScalarField phiStar
    (
        "phiStar",
        fvc::flux(U + dtk*gradp) - dtk*fvc::snGrad(p)*mesh.magSf()
    );

    fvScalarMatrix psiEqn(fvm::laplacian(psi) == fvc::div(phiStar)/dtk);
    psiEqn.setReference(pRefCell, 0);
    psiEqn.solve(mesh.solver(p.name()));

    phi = phiStar - dtk*psiEqn.flux();

    U -= dtk*fvc::grad(psi);
    U.correctBoundaryConditions();

    p += psi;
    p.correctBoundaryConditions();

    Info<< "continuity: stage " << stage + 1 << " max|div(phi)|*deltaT = "
        << gMax(mag(fvc::div(phi))().primitiveField())*dt.value() << endl;
}
