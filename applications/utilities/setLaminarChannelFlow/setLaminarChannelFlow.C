// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    setLaminarChannelFlow

Description
    Set U to the laminar profile of the channel at the bulk velocity of
    constant/drivingForceProperties (constantFlowRate), plus an optional
    divergence-free perturbation, and write it with its face flux.

    Closed channel (bottom and top walls):  u = 6 Ub eta (1 - eta)
    Open channel (slip top):                 u = 3/2 Ub eta (2 - eta)
    with eta = (y - y0)/h.  The perturbation has the stream function
    psi = A h/pi sin(2 pi x/Lx) sin^2(pi eta) (1 + cos(2 pi z/Lz)/2).

    -mode B adds the decaying mode u' = B sin(2 pi z/Lz) sin(pi eta) e_x
    (open channel: sin(pi eta/2)), an exact Navier-Stokes solution on top of
    the laminar profile: uniform in x with v = w = 0, so no convection acts
    on it, and of zero mean, so the flow-rate controller leaves it.  It
    decays as exp(-nu (k_z^2 + k_y^2) t), k_z = 2 pi/Lz, k_y = pi/h (open:
    pi/2h); on the grid it is an eigenvector of the discrete Laplacian
    (eigenvalue (2/dz^2)(1 - cos k_z dz) + (2/dy^2)(1 - cos k_y dy)).  It
    needs z periodic.

Usage
    \verbatim
    setLaminarChannelFlow                   // profile only
    setLaminarChannelFlow -perturb 0.1      // plus perturbation, A = 0.1 Ub
    setLaminarChannelFlow -mode 0.1         // plus the decaying mode, B = 0.1 Ub
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "slipFvPatchFields.H"
#include "mathematicalConstants.H"

using constant::mathematical::pi;
using constant::mathematical::twoPi;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Set the laminar channel profile as the initial U");
    argList::addOption("perturb", "A", "Perturbation amplitude / Ubar");
    argList::addOption("mode", "B", "Amplitude / Ubar of the decaying mode");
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
    const scalar Ub = drivingDict.subDict("constantFlowRateCoeffs").get<scalar>("Ubar");
    const scalar A = args.getOrDefault<scalar>("perturb", 0)*Ub;
    const scalar B = args.getOrDefault<scalar>("mode", 0)*Ub;
    if (B != 0 && (!grid.periodic(vector::Z) || grid.nCells()[vector::Z] < 3))
    {
        FatalErrorInFunction
            << "-mode needs a periodic z direction of at least 3 cells"
            << " (the mode varies as sin(2 pi z/Lz))" << exit(FatalError);
    }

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

    // Open channel when the top boundary is free slip
    bool open = false;
    forAll(U.boundaryField(), patchi)
    {
        const fvPatch& fp = mesh.boundary()[patchi];
        if (isA<slipFvPatchVectorField>(U.boundaryField()[patchi]) && fp.size())
        {
            open = open || gAverage(fp.nf()().component(vector::Y)) > 0.5;
        }
    }
    reduce(open, orOp<bool>());

    const point& o = grid.origin();
    const vector Lv(cmptMultiply(grid.spacing(), vector(grid.nCells())));

    forAll(U, celli)
    {
        const point& c = mesh.C()[celli];
        const scalar eta = (c.y() - o.y())/Lv.y();
        const scalar kx = twoPi*(c.x() - o.x())/Lv.x();
        const scalar kz = twoPi*(c.z() - o.z())/Lv.z();
        const scalar fz = 1 + 0.5*std::cos(kz);
        const scalar mode =
            B*std::sin(kz)*std::sin((open ? 0.5 : 1)*pi*eta);

        U[celli] = vector
        (
            (open ? 1.5*eta*(2 - eta) : 6*eta*(1 - eta))*Ub
          + A*std::sin(kx)*std::sin(twoPi*eta)*fz + mode,
           -A*2*Lv.y()/Lv.x()*std::cos(kx)*sqr(std::sin(pi*eta))*fz,
            0
        );
    }
    U.correctBoundaryConditions();

    Info<< "Setting the laminar " << (open ? "open" : "closed")
        << "-channel profile, Ubar " << Ub << ", perturbation " << A
        << ", decaying mode " << B << endl;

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
