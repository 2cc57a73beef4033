// After the stages: spheres with given motion take the step's hydrodynamic
// force and torque and move (held fixed, or with the prescribed motion);
// in mode dem the particles alone take the step

if (immersed && !ibm.perStage())
{
    ibm.endStep(particles());
    section(6);
    particles->evolve(runTime.deltaTValue());
    section(7);
}
else if (!coupling.fluid())
{
    sectionClock.timeIncrement();
    particles->evolve(runTime.deltaTValue());
    section(7);
}
if (immersed)
{
    ibm.report(Info);
}
