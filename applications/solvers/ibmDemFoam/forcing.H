// SPDX-License-Identifier: GPL-3.0-or-later
// Forcing of the stage: from the explicit predictor u~, fIbm drives the
// markers of the immersed boundaries to the spheres' velocity and the
// fringe region's cells to its stream

if (forcing)
{
    // u~ = u + dt (explicit terms + 2 alpha nu lap(u)) - 2 alpha dt grad(p)
    if (cartesianOperators)
    {
        cartesianOps->predictor
        (
            p, nu.value(), stage, dt, crankNicolson, uTilde
        );
    }
    else
    {
        volVectorField Ut
        (
            U + deltaT*explicitTermsPtr() - deltaTk*fvc::grad(p)
        );
        if (crankNicolson)
        {
            Ut += (2*alphak*deltaT*nu)*fvc::laplacian(U);
        }
        uTilde = Ut.primitiveField();
    }
}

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
        particleEqn.beginStage(particles(), U.primitiveField(), stage, dt);
    }
    else if (stage == 0)
    {
        ibm.beginStep(particles(), dt);
    }
    ibm.correct(uTilde, fIbm.primitiveFieldRef(), stage, dt);
}
if (fringe.active())
{
    fringe.addForcing(uTilde, fIbm.primitiveFieldRef(), dt);
}
timers.stop(forcingTime);
