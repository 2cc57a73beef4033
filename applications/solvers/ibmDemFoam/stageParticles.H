// SPDX-License-Identifier: GPL-3.0-or-later
// Free spheres move at every stage: their particle equation gives the
// stage's hydrodynamic force and torque (the marker forces and the change
// of the fluid momentum inside them), held constant over the DEM substeps
// of its dt_k

if (immersed && ibm.perStage())
{
    particleEqn.endStage(particles(), U.primitiveField(), stage, dt);
    timers.stop(particleEquationsTime);
    particles->evolve(dtk);
    timers.stop(demTime);
}
