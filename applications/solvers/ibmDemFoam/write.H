// SPDX-License-Identifier: GPL-3.0-or-later
// Output of the step: the driving force's series, the fields at write
// times, and the cloud with the spheres' hydrodynamic force and torque

if (coupling.fluid())
{
    driving->write(U);
}

runTime.write();

if (particles.valid())
{
    particles->write();
    if (immersed)
    {
        particleEqn.write(particles());
    }
}

runTime.printExecutionTime(Info);
