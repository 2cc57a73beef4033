// Free spheres move at every stage: the stage's hydrodynamic force and
// torque (the marker forces and the change of the fluid momentum inside
// them) held constant over the DEM substeps of its 2 alpha_k dt

if (immersed && ibm.perStage())
{
    ibm.endStage(particles(), U.primitiveField(), stage, runTime.deltaTValue());
    section(6);
    particles->evolve(2*lowStorageRK3::alpha[stage]*runTime.deltaTValue());
    section(7);
}
