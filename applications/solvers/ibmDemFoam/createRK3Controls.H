// SPDX-License-Identifier: GPL-3.0-or-later
// Settings fixed for the run: the RK3 dictionary of fvSolution

const scalar startDeltaT = runTime.deltaTValue();

const dictionary& rk3Dict = mesh.solutionDict().subDict("RK3");

enum class viscousSchemeType { explicitEuler, crankNicolson };

const Enum<viscousSchemeType> viscousSchemeNames
({
    { viscousSchemeType::explicitEuler, "explicit" },
    { viscousSchemeType::crankNicolson, "crankNicolson" },
});

const bool crankNicolson =
    checkedInput::getEnum(rk3Dict, "viscousScheme", viscousSchemeNames)
 == viscousSchemeType::crankNicolson;

Info<< "Viscous terms: " << (crankNicolson ? "Crank-Nicolson" : "explicit")
    << endl;

// The stage operations: OpenFOAM's fvm/fvc with the fvSolution solvers, or
// (i,j,k) stencils with direct FFT solves (same results to round-off)
enum class stageOperatorsType { generic, cartesian };

const Enum<stageOperatorsType> stageOperatorsNames
({
    { stageOperatorsType::generic, "generic" },
    { stageOperatorsType::cartesian, "cartesian" },
});

const bool cartesianOperators =
    checkedInput::getEnum(rk3Dict, "operators", stageOperatorsNames)
 == stageOperatorsType::cartesian;

autoPtr<cartesianStage> cartesianOps;
// The explicit terms of a stage with the generic operators (cartesianStage
// holds its own)
autoPtr<volVectorField> explicitTermsPtr;
if (cartesianOperators)
{
    cartesianOps.reset(new cartesianStage(mesh));
}
else
{
    if (rk3Dict.found("convection", keyType::LITERAL))
    {
        FatalIOErrorInFunction(rk3Dict)
            << "Keyword 'convection' in dictionary " << rk3Dict.name()
            << " belongs to operators cartesian; with operators generic the"
            << " convection is system/fvSchemes div(phi,U)" << exit(FatalIOError);
    }
    explicitTermsPtr.reset
    (
        new volVectorField
        (
            IOobject("explicitTerms", runTime.timeName(), mesh),
            mesh,
            dimensionedVector(dimAcceleration, Zero)
        )
    );
}

// The RK3 stability limit of the convection on the Courant number (maxCo
// may not exceed it; a step above it diverges)
const scalar courantLimit =
    cartesianOps.valid() ? cartesianOps->courantLimit() : std::sqrt(3.0);

const cartesianGrid& grid = cartesianGrid::New(mesh);
grid.writeInfo(Info);
processorBoxes::New(mesh).writeInfo(Info);

// Inverse spacing, zero across an empty (2D) direction
vector rSpacing(Zero);
for (direction d = 0; d < 3; ++d)
{
    rSpacing[d] = grid.empty(d) ? 0 : 1/grid.spacing()[d];
}


// The largest sum_d |u_d|/h_d over the cells (the Courant number per unit
// time step), VGREAT if any velocity is not finite: one pass, reduced
auto courantPerDt = [&rSpacing](const vectorField& u)
{
    scalar c = 0;
    bool finite = true;
    for (const vector& v : u)
    {
        const scalar cv = cmptMag(v) & rSpacing;
        c = max(c, cv);
        finite = finite && cv <= VGREAT;
    }
    return returnReduce(finite ? c : VGREAT, maxOp<scalar>());
};

// Set at the end of each step (checkStep.H), for the next step's deltaT
scalar CoPerDt = -1;
