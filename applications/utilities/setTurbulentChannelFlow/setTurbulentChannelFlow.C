// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    setTurbulentChannelFlow

Description
    Set U to a turbulent-like channel field that turns turbulent within a
    few tens of bulk time units, at the bulk velocity Ubar of
    constant/drivingForceProperties (constantFlowRate), and write it with
    its face flux.  Streamwise x, wall-normal y, spanwise z; the bottom is a
    wall, the top a wall (closed channel) or slip (open channel, found from
    U's boundary condition).

    Mean profile: Reichardt's law of the wall
        U+ = ln(1 + 0.41 d+)/0.41 + 7.8 (1 - exp(-d+/11) - d+/11 exp(-d+/3))
    of the distance d to the nearest wall, with the u_tau that gives Ubar.

    Streaks: u' = S Ubar g(d+) cos(2 pi n z/Lz), n streak pairs about 100
    wall units apart, g peaking at d+ = 30 with value 1.

    Vortices: u' = curl(A), A = f(eta) sum_m a_m cos(kx x + kz z + phi_m),
    kx = 2 pi (0..3)/Lx, kz = 2 pi (-4..4)/Lz, random a_m and phi_m (seed),
    f = eta^2 (1 - eta)^2 (closed) or eta^2 (1 - eta) (open), eta = y/Ly, so
    the perturbation is divergence-free and vanishes at the walls (and its
    normal component at a slip top); scaled so that its rms is V Ubar.

    Over a sediment bed (-bed h): the bed's top at y = h is the bottom
    wall of all of the above (eta = (y - h)/(Ly - h)), and U is zero below
    it; Ubar stays the mean over the whole height; the
    amplitudes are relative to the bulk velocity above the bed.

Usage
    \verbatim
    setTurbulentChannelFlow -streaks 0.1 -vortices 0.1 -seed 1 [-bed 4.5]
    \endverbatim
    (these are the defaults; no bed).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "Random.H"
#include "mathematicalConstants.H"

using constant::mathematical::twoPi;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{
    // Reichardt's law of the wall
    Foam::scalar uPlus(const Foam::scalar d)
    {
        return Foam::log(1 + 0.41*d)/0.41
          + 7.8*(1 - Foam::exp(-d/11) - d/11*Foam::exp(-d/3));
    }

    // One vortical mode of the vector potential
    struct waveMode
    {
        Foam::scalar kx, kz;
        Foam::vector a, phase;
    };
}


int main(int argc, char *argv[])
{
    argList::addNote("Set a turbulent-like channel field as the initial U");
    argList::addOption("streaks", "S", "Streak amplitude / Ubar (0.1)");
    argList::addOption("vortices", "V", "Vortex rms / Ubar (0.1)");
    argList::addOption("seed", "N", "Random seed of the vortices (1)");
    argList::addOption("bed", "h", "Height of the bed's top: the bottom wall (0)");
    argList::noFunctionObjects();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const cartesianGrid& grid = cartesianGrid::New(mesh);

    IOdictionary drivingDict
    (
        IOobject
        (
            "drivingForceProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const scalar Ub =
        drivingDict.subDict("constantFlowRateCoeffs").get<scalar>("Ubar");
    const scalar nu = dimensionedScalar("nu", dimViscosity, transport).value();
    const label seed = args.getOrDefault<label>("seed", 1);
    const scalar bed = args.getOrDefault<scalar>("bed", 0);

    volVectorField U
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    );

    // Open channel: the top (y max) boundary does not fix U
    bool open = false;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fp = mesh.boundary()[patchi];
        if (!fp.coupled() && fp.size() && fp.nf()()[0].y() > 0.5)
        {
            open = open || !U.boundaryField()[patchi].fixesValue();
        }
    }
    reduce(open, orOp<bool>());

    const point& o = grid.origin();
    const vector L(cmptMultiply(grid.spacing(), vector(grid.nCells())));
    const label ny = grid.nCells().y();
    if (bed < 0 || bed > 0.9*L.y())
    {
        FatalErrorInFunction
            << "option -bed " << bed << ": the bed's top must lie in [0, "
            << 0.9*L.y() << "] (0.9 of the height above the bottom)"
            << exit(FatalError);
    }
    // The flow's bottom wall: the bed's top; Ly its height below the top
    const scalar y0 = o.y() + bed, Ly = L.y() - bed;
    // The amplitudes relative to the bulk velocity of the fluid above the bed
    const scalar S = args.getOrDefault<scalar>("streaks", 0.1)*Ub*L.y()/Ly;
    const scalar V = args.getOrDefault<scalar>("vortices", 0.1)*Ub*L.y()/Ly;
    // Negative inside the bed
    auto wallDistance = [&](scalar y)
    {
        return open ? y - y0 : min(y - y0, y0 + Ly - y);
    };

    // u_tau of the law of the wall whose bulk is Ub (bisection)
    auto bulk = [&](scalar uTau)
    {
        scalar sum = 0;
        for (label j = 0; j < ny; ++j)
        {
            const scalar d = (j + 0.5)*grid.spacing().y();
            const scalar dw = wallDistance(o.y() + d);
            sum += dw > 0 ? uTau*uPlus(dw*uTau/nu) : 0;
        }
        return sum/ny;
    };
    scalar lo = 0, hi = Ub;
    for (label iter = 0; iter < 100; ++iter)
    {
        const scalar mid = 0.5*(lo + hi);
        (bulk(mid) < Ub ? lo : hi) = mid;
    }
    const scalar uTau = 0.5*(lo + hi);
    const scalar scale = Ub/bulk(uTau);
    const label nStreaks = max(1, round(L.z()*uTau/(100*nu)));

    // The vortical modes, identical on every processor
    Random rnd(seed);
    DynamicList<waveMode> modes;
    for (label m = 0; m <= 3; ++m)
    {
        for (label n = -4; n <= 4; ++n)
        {
            if (m == 0 && n <= 0)
            {
                continue;
            }
            waveMode md;
            md.kx = twoPi*m/L.x();
            md.kz = twoPi*n/L.z();
            for (direction c = 0; c < 3; ++c)
            {
                md.a[c] = 2*rnd.sample01<scalar>() - 1;
                md.phase[c] = twoPi*rnd.sample01<scalar>();
            }
            modes.append(md);
        }
    }

    // Vortical perturbation: u = curl(f(eta) sum a cos(theta))
    vectorField du(mesh.nCells(), Zero);
    forAll(du, celli)
    {
        const point& c = mesh.C()[celli];
        const scalar eta = (c.y() - y0)/Ly;
        if (eta <= 0)
        {
            continue;
        }
        const scalar f =
            open ? sqr(eta)*(1 - eta) : sqr(eta*(1 - eta));
        const scalar df =
        (
            open ? eta*(2 - 3*eta) : 2*eta*(1 - eta)*(1 - 2*eta)
        )/Ly;
        vector u(Zero);
        for (const waveMode& md : modes)
        {
            const scalar th = md.kx*(c.x() - o.x()) + md.kz*(c.z() - o.z());
            const vector C
            (
                std::cos(th + md.phase.x()),
                std::cos(th + md.phase.y()),
                std::cos(th + md.phase.z())
            );
            const vector Sn
            (
                std::sin(th + md.phase.x()),
                std::sin(th + md.phase.y()),
                std::sin(th + md.phase.z())
            );
            u.x() += md.a.z()*df*C.z() + md.a.y()*f*md.kz*Sn.y();
            u.y() += -md.a.x()*f*md.kz*Sn.x() + md.a.z()*f*md.kx*Sn.z();
            u.z() += -md.a.y()*f*md.kx*Sn.y() - md.a.x()*df*C.x();
        }
        du[celli] = u;
    }
    // The rms over the fluid above the bed
    label nFluid = 0;
    forAll(du, celli)
    {
        nFluid += mesh.C()[celli].y() > y0;
    }
    const scalar rms =
        Foam::sqrt(gSum(magSqr(du))/max(returnReduce(nFluid, sumOp<label>()), 1));
    du *= V/max(rms, VSMALL);

    forAll(U, celli)
    {
        const point& c = mesh.C()[celli];
        const scalar dPlus = wallDistance(c.y())*uTau/nu;
        if (dPlus <= 0)
        {
            U[celli] = Zero;
            continue;
        }
        const scalar g = dPlus/30*Foam::exp(0.5*(1 - sqr(dPlus/30)));
        U[celli] = du[celli] + vector
        (
            scale*uTau*uPlus(dPlus)
          + S*g*std::cos(twoPi*nStreaks*(c.z() - o.z())/L.z()),
            0,
            0
        );
    }
    U.correctBoundaryConditions();

    Info<< "Setting a turbulent-like " << (open ? "open" : "closed")
        << "-channel field: Ubar " << Ub << ", law-of-the-wall u_tau "
        << uTau << " (Re_tau " << uTau*(open ? Ly : 0.5*Ly)/nu
        << "), " << nStreaks << " streak pairs of amplitude " << S
        << ", " << modes.size() << " vortical modes of rms " << V
        << " (seed " << seed << ")";
    if (bed > 0)
    {
        Info<< ", over a bed of height " << bed;
    }
    Info<< endl;

    surfaceScalarField phi
    (
        IOobject
        (
            "phi",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        fvc::flux(U)
    );

    U.write();
    phi.write();

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
