// After the stages: the step's hydrodynamic force and torque to the cloud,
// which moves the particles (held fixed, or with the prescribed motion)

if (ibm.active())
{
    ibm.endStep(particles());
    particles->evolve(runTime.deltaTValue());
    ibm.report(Info);
    section(6);
}
