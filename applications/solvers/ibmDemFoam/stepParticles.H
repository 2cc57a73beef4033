// SPDX-License-Identifier: GPL-3.0-or-later
// After the stages: spheres with given motion take the step's hydrodynamic
// force and torque and move (held fixed, or with the prescribed motion);
// in mode dem the particles alone take the step

if (immersed && !ibm.perStage())
{
    particleEqn.endStep(particles());
    timers.stop(particleEquationsTime);
    particles->evolve(runTime.deltaTValue());
    timers.stop(demTime);
}
else if (!coupling.fluid())
{
    particles->evolve(runTime.deltaTValue());
    timers.stop(demTime);
}
if (immersed)
{
    ibm.report(Info);
}
