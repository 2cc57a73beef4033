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

Usage
    \verbatim
    setTurbulentChannelFlow -streaks 0.1 -vortices 0.1 -seed 1
    \endverbatim
    (these are the defaults).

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
    const scalar S = args.getOrDefault<scalar>("streaks", 0.1)*Ub;
    const scalar V = args.getOrDefault<scalar>("vortices", 0.1)*Ub;
    const label seed = args.getOrDefault<label>("seed", 1);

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
    auto wallDistance = [&](scalar y)
    {
        return open ? y - o.y() : min(y - o.y(), o.y() + L.y() - y);
    };

    // u_tau of the law of the wall whose bulk is Ub (bisection)
    auto bulk = [&](scalar uTau)
    {
        scalar sum = 0;
        for (label j = 0; j < ny; ++j)
        {
            const scalar d = (j + 0.5)*grid.spacing().y();
            sum += uTau*uPlus(wallDistance(o.y() + d)*uTau/nu);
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
        const scalar eta = (c.y() - o.y())/L.y();
        const scalar f =
            open ? sqr(eta)*(1 - eta) : sqr(eta*(1 - eta));
        const scalar df =
        (
            open ? eta*(2 - 3*eta) : 2*eta*(1 - eta)*(1 - 2*eta)
        )/L.y();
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
    const scalar rms = Foam::sqrt(gSum(magSqr(du))/returnReduce(du.size(), sumOp<label>()));
    du *= V/max(rms, VSMALL);

    forAll(U, celli)
    {
        const point& c = mesh.C()[celli];
        const scalar dPlus = wallDistance(c.y())*uTau/nu;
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
        << uTau << " (Re_tau " << uTau*(open ? L.y() : 0.5*L.y())/nu
        << "), " << nStreaks << " streak pairs of amplitude " << S
        << ", " << modes.size() << " vortical modes of rms " << V
        << " (seed " << seed << ")" << endl;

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
