// Immersed boundaries: constant/immersedBoundaryProperties (none, or
// active no: the fluid alone) and the cloud of their spheres; the fringe

immersedBoundary ibm(mesh);

autoPtr<demCloud> particles;
if (ibm.active())
{
    particles.reset(new demCloud(mesh, ibm.cloudName()));
    ibm.checkCloud(particles());
}

// A fringe region (constant/fringeProperties; none without it): the slab
// where the flow is driven back to a uniform stream
fringeRegion fringe(mesh);

// The explicit predictor u~ of a stage, which the forcing corrects
vectorField uTilde;
const bool forcing = ibm.active() || fringe.active();
