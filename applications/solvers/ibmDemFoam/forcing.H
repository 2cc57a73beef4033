// Immersed-boundary forcing of the stage: from the explicit predictor u~
// (uTilde, formed by the stage's UEqn), fIbm drives the markers to the
// spheres' velocity, and the fringe region's cells to its stream

// Each adds to fIbm where it acts, having cleared what it added last
if (fringe.active())
{
    fringe.clear(fIbm.primitiveFieldRef());
}
if (immersed)
{
    // Free spheres where the last stage left them, with the fluid inside
    // them now; given motion: once per step
    if (ibm.perStage())
    {
        ibm.beginStage
        (
            particles(), U.primitiveField(), stage, runTime.deltaTValue()
        );
    }
    else if (stage == 0)
    {
        ibm.beginStep(particles(), runTime.deltaTValue());
    }
    ibm.correct(uTilde, fIbm.primitiveFieldRef(), stage, runTime.deltaTValue());
}
if (fringe.active())
{
    fringe.addForcing(uTilde, fIbm.primitiveFieldRef(), runTime.deltaTValue());
}
