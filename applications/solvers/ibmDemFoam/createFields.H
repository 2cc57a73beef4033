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
#include "createImmersedBoundary.H"

autoPtr<drivingForce> driving(drivingForce::New(mesh));

// Immersed-boundary forcing of a stage (forcing.H)
volVectorField fIbm
(
    IOobject("fIbm", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(dimAcceleration, Zero)
);

// Wall-clock time of the parts of a step, reported at the end
const wordList sectionNames
({
    "explicit terms", "momentum solve", "flux and divergence",
    "Poisson solve", "corrections", "immersed-boundary forcing",
    "particle equations", "DEM", "time-step control and output"
});
scalarList sectionTime(sectionNames.size(), Zero);
// The parts the mode solves, for the report
boolList sectionSolved(sectionNames.size(), coupling.fluid());
sectionSolved[5] = forcing;
sectionSolved[6] = immersed;
sectionSolved[7] = coupling.particles();
sectionSolved[8] = coupling.fluid();
clockTime sectionClock;
auto section = [&](const label i)
{
    sectionTime[i] += sectionClock.timeIncrement();
};

// Wall-clock bookkeeping of the progress line
clockTime progressClock;
scalar progressSimTime = runTime.value();
label progressStep = 0;
