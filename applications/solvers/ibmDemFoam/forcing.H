// Immersed-boundary forcing of the stage: from the explicit predictor u~
// (uTilde, formed by the stage's UEqn), fIbm drives the markers to the
// spheres' velocity

if (ibm.active())
{
    if (stage == 0)
    {
        ibm.beginStep(particles(), runTime.deltaTValue());
    }
    ibm.correct(uTilde, fIbm.primitiveFieldRef(), stage, runTime.deltaTValue());
}
