// Stage projection: the flux interpolated from u*, a constant-coefficient
// Poisson equation for the increment psi, the flux made divergence-free with
// the face gradient of psi, and the cell velocity corrected with the cell
// gradient (on a uniform grid the reconstruction of the face corrections).
// A Rhie-Chow-like exchange of the old pressure gradient would add an error
// of order deltaT h^2 and make the scheme first order in time.
{
    surfaceScalarField phiStar("phiStar", fvc::flux(U));
    const volScalarField divPhiStar(fvc::div(phiStar));

    // A zero initial guess keeps a restarted run identical to a continued one
    psi = dimensionedScalar(psi.dimensions(), Zero);

    fvScalarMatrix psiEqn(fvm::laplacian(psi) == divPhiStar/dtk);
    psiEqn.setReference(pRefCell, 0);
    section(2);
    psiEqn.solve(mesh.solver(p.name()));
    section(3);

    phi = phiStar - dtk*psiEqn.flux();

    U -= dtk*fvc::grad(psi);
    U.correctBoundaryConditions();

    p += psi;
    p.correctBoundaryConditions();

    Info<< "continuity: stage " << stage + 1 << " max|div(phi)|*deltaT before "
        << gMax(mag(divPhiStar)().primitiveField())*dt.value()
        << " after "
        << gMax(mag(fvc::div(phi))().primitiveField())*dt.value() << endl;
    section(4);
}
