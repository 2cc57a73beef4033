// SPDX-License-Identifier: GPL-3.0-or-later
// The checks of the step, before anything of it is written (write.H): a
// run that went wrong stops with a FatalError, and the last write stays
// as it was.  The pass over U gives the next step's Courant number too
// (setRK3DeltaT.H); p, which enters U at the next stage, is checked at
// write times only; the particles check themselves after every evolve.
{
    const messagePrecision messages;    // the texts built here print as Info
    const scalar dt = runTime.deltaTValue();
    CoPerDt = courantPerDt(U.primitiveField());
    const scalar Co = CoPerDt*dt;
    const bool badU = CoPerDt == VGREAT;
    // Twice maxCo, and no less than the stability limit of the scheme's
    // convection: a fixed step may run above maxCo
    const scalar maxCoStop = max(2*maxCo, courantLimit);

    // The cells to name (the first few where isBad(c))
    auto cellsWhere = [&](const std::function<bool(label)>& isBad)
    {
        OStringStream found;
        label n = 0;
        forAll(U, c)
        {
            if (isBad(c) && n++ < 5)
            {
                found<< "    cell " << c << " at " << mesh.C()[c] << ": U "
                    << U[c] << ", p " << p[c] << nl;
            }
        }
        if (n > 5)
        {
            found<< "    and " << n - 5 << " more cells" << nl;
        }
        return string(found.str());
    };
    const string advice
    (
        "The last write is kept. Lower deltaT (system/controlDict), or with"
        " adjustTimeStep yes lower maxCo; with free spheres raise virtualMass"
        " (constant/immersedBoundaryProperties), and for innerFluid rigid use"
        " nPasses 1: with multi-direct forcing the rigid inner fluid is"
        " unstable at low density ratios."
    );
    if (coupling.fluid() && badU)
    {
        OStringStream head;
        head<< "The velocity is not finite after the step to time "
            << runTime.timeName() << " (deltaT " << dt << "):";
        runGuard::stop
        (
            true, head.str(),
            cellsWhere([&](label c){ return !((cmptMag(U[c]) & rSpacing) <= VGREAT); }),
            advice
        );
    }
    if (coupling.fluid() && Co > maxCoStop)
    {
        OStringStream head;
        head<< "The solution diverges: the Courant number of the step to time "
            << runTime.timeName() << " is " << Co << " (deltaT " << dt
            << "), above " << maxCoStop << ", twice maxCo " << maxCo
            << " (system/controlDict, "
            << (adjustTimeStep ? "adjustTimeStep yes" : "fixed deltaT")
            << ") and at least " << courantLimit << ", the stability limit of"
            << " the convection (fvSolution RK3 convection); the cells above it:";
        runGuard::stop
        (
            true, head.str(),
            cellsWhere([&](label c){ return (cmptMag(U[c]) & rSpacing)*dt > maxCoStop; }),
            advice
        );
    }
    // The flow's velocity scale: the largest |u_x| + |u_y| + |u_z| of the
    // cells is at most CoPerDt times the largest spacing
    scalar hMax = 0;
    for (direction d = 0; d < 3; ++d)
    {
        hMax = rSpacing[d] > 0 ? max(hMax, 1/rSpacing[d]) : hMax;
    }
    const scalar uScale = CoPerDt*hMax;
    if (immersed && coupling.fluid() && ibm.residualMax() > 2*uScale)
    {
        label id;
        point x;
        const bool here = ibm.residualWorst(id, x) == ibm.residualMax();
        OStringStream found;
        if (here && id >= 0)
        {
            found<< "    sphere id " << id << " at " << x << nl;
        }
        OStringStream head;
        head<< "The immersed-boundary forcing fails at time "
            << runTime.timeName() << ": its residual |U_d - U| max "
            << ibm.residualMax() << " is above twice the flow's velocity"
            << " scale " << uScale << " (the largest |u_x| + |u_y| + |u_z|"
            << " of the cells bounds it):";
        runGuard::stop(true, head.str(), found.str(), advice);
    }
    if (coupling.fluid() && runTime.writeTime())
    {
        bool badP = false;
        for (const scalar v : p.primitiveField())
        {
            badP = badP || !std::isfinite(v);
        }
        OStringStream head;
        head<< "The pressure is not finite after the step to time "
            << runTime.timeName() << ":";
        runGuard::stop
        (
            badP, head.str(),
            badP ? cellsWhere([&](label c){ return !std::isfinite(p[c]); }) : string(),
            advice
        );
    }
    if (immersed && fringe.active())
    {
        const demParticles& owned = particles->particles();
        fringe.checkParticles
        (
            owned.x(), owned.d(), owned.id(),
            ibm.kernel().halfWidth(), ibm.kernel().type()
        );
    }
}
