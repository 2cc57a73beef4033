// Immersed boundaries: constant/immersedBoundaryProperties (none, or
// active no: the fluid alone) and the cloud of their spheres

immersedBoundary ibm(mesh);

autoPtr<demCloud> particles;
if (ibm.active())
{
    particles.reset(new demCloud(mesh, ibm.cloudName()));
    ibm.checkCloud(particles());
}

// The explicit predictor u~ of a stage, which the forcing corrects
vectorField uTilde;
