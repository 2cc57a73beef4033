// SPDX-License-Identifier: GPL-3.0-or-later
Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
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

const dimensionedScalar nu("nu", dimViscosity, transportProperties);
checkedInput::checkRange(transportProperties, "nu", nu.value(), 0.0, GREAT, true);

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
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

// Coupled patch values as written by decomposePar need not be current
U.correctBoundaryConditions();
p.correctBoundaryConditions();

#include "createPhi.H"

// Pressure increment of a stage's projection
volScalarField psi
(
    IOobject("psi", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(p.dimensions(), Zero),
    p.boundaryField().types()
);
mesh.setFluxRequired(psi.name());

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell(p, mesh.solutionDict().subDict("RK3"), pRefCell, pRefValue);

// Explicit right-hand side of the stage before, R(u^{k-2})
volVectorField Rold
(
    IOobject("Rold", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(dimAcceleration, Zero)
);

// Before the driving force, which starts its output file: bad input here
// stops the run with nothing written
#include "createCoupling.H"

autoPtr<drivingForce> driving(drivingForce::New(mesh));

// Immersed-boundary forcing of a stage (forcing.H)
volVectorField fIbm
(
    IOobject("fIbm", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(dimAcceleration, Zero)
);
