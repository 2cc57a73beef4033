// SPDX-License-Identifier: GPL-3.0-or-later
// Time step from the convective CFL number and the viscous stability limit
// (CoPerDt: the largest sum_d |u_d|/h_d of the cells, VGREAT if any is not
// finite)
{
    const scalar dt = runTime.deltaTValue();
    // The pass of checkStep.H at the end of the last step gave CoPerDt
    if (CoPerDt < 0)
    {
        CoPerDt = courantPerDt(U.primitiveField());
    }
    const scalar DiPerDt = nu.value()*magSqr(rSpacing);

    Info<< "Courant number max: " << CoPerDt*dt
        << "  viscous number: " << DiPerDt*dt << endl;

    if (adjustTimeStep)
    {
        const scalar dtMax = min
        (
            maxCo/max(CoPerDt, VSMALL),
            maxDi/max(DiPerDt, VSMALL)
        );
        runTime.setDeltaT(nextWriteDeltaT(runTime, min(min(dtMax, 1.2*dt), maxDeltaT)), false);
        Info<< "deltaT = " << runTime.deltaTValue() << endl;
    }
    if (CoPerDt == VGREAT || runTime.deltaTValue() < minDeltaT)
    {
        FatalErrorInFunction
            << "The solution diverges at time " << runTime.timeName()
            << ": the largest velocity is " << CoPerDt/cmptMax(rSpacing)
            << " and the time step " << runTime.deltaTValue()
            << " fell below minDeltaT " << minDeltaT
            << " (system/controlDict; default 1e-6 of the first deltaT, "
            << startDeltaT << "). With free spheres in a dense bed at a "
            << "coarse D/dx, a larger virtualMass in "
            << "constant/immersedBoundaryProperties stabilises the coupling "
            << "(tutorials/ibmDemFoam/TO1/README.md)."
            << exit(FatalError);
    }

    if (!adjustTimeStep && (CoPerDt*dt > maxCo || DiPerDt*dt > maxDi))
    {
        WarningInFunction
            << "deltaT " << dt << " exceeds the stability limits maxCo "
            << maxCo << " / maxDi " << maxDi << endl;
    }
}
