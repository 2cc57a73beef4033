// Stage projection of pEqn.H on the (i,j,k) structure (RK3 operators
// cartesian): fluxes of u*, the Poisson equation for psi solved directly,
// the corrections
{
    cartesianOps->fluxAndDivergence(U, dtk);
    section(2);

    cartesianOps->solvePressure(psi, pRefCell);
    section(3);

    cartesianOps->correct
    (
        U, p, psi, phi, dtk, stage == lowStorageRK3::nStages - 1
    );

    Info<< "continuity: stage " << stage + 1 << " max|div(phi)|*deltaT before "
        << cartesianOps->maxDivBefore()*dt << " after "
        << cartesianOps->maxDivAfter()*dt << endl;
    section(4);
}
