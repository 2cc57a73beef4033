/*---------------------------------------------------------------------------*\
Application
    ibmDemFoam

Description
    Particle-resolved DNS of sediment transport on a uniform Cartesian grid:
    incompressible Navier-Stokes with the low-storage three-stage
    Runge-Kutta fractional-step scheme of Uhlmann (2005): explicit central
    convection, viscous terms Crank-Nicolson or explicit, and a pressure
    projection at every stage (constant-coefficient Poisson equation solved
    by the fvSolution 'p' solver).  Periodic in x and z, walls or free slip
    in y, driven by a drivingForce (constant flow rate or pressure gradient).

    The stage operations are OpenFOAM's generic fvm/fvc operators
    (UEqn.H, pEqn.H), or, with 'operators cartesian', the same equations on
    the grid's (i,j,k) structure with direct FFT Helmholtz and Poisson
    solves (UEqnCartesian.H, pEqnCartesian.H; src/fluid/cartesianStage):
    the same results to round-off, several times faster.

    Immersed-boundary forcing enters each stage between the explicit
    predictor and the momentum step (forcing.H).  Free spheres move at
    every stage after its projection (moveStageParticles.H: the particle
    equations with the fluid inside them, the DEM substeps of the stage);
    spheres with given motion once per step (moveParticles.H).
    constant/couplingProperties chooses what is solved: fluid, dem,
    fixedBed or coupled (couplingMode.H).

Usage
    \verbatim
    blockMesh
    ibmDemFoam
    decomposePar && mpirun -np 2 ibmDemFoam -parallel && reconstructPar
    \endverbatim

    system/fvSolution:
    \verbatim
    solvers
    {
        p  { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0; }
        U  { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
    }
    RK3
    {
        viscousScheme   crankNicolson;  // or explicit
        operators       cartesian;      // or generic: fvm/fvc and the
                                        // solvers above (any grid layer mesh)
        pRefCell        0;
        pRefValue       0;
    }
    \endverbatim

    system/controlDict, besides the usual entries:
    \verbatim
    adjustTimeStep   yes;
    maxCo            1;       // convective CFL, (0, 1.7]
    maxDi            0.5;     // viscous number dt nu sum(1/h^2); explicit only
    maxDeltaT        1;
    minDeltaT        1e-9;    // optional: below it the run stops as diverged
                              // (default 1e-6 of the first deltaT)
    progressInterval 10;      // steps between progress lines
    \endverbatim

    constant/transportProperties: nu; constant/drivingForceProperties: see
    drivingForce.H.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "drivingForce.H"
#include "lowStorageRK3.H"
#include "cartesianStage.H"
#include "checkedInput.H"
#include "clockTime.H"
#include "platformTuning.H"
#include "immersedBoundary.H"
#include "couplingMode.H"
#include "fringeRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Particle-resolved DNS of sediment transport: Runge-Kutta"
        " fractional-step channel flow on a uniform Cartesian grid."
    );

    platformTuning::keepLargeAllocations();
    platformTuning::preferSharedMemoryCopy();

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createRK3Controls.H"
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readRK3Controls.H"
        #include "setRK3DeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        for (label stage = 0; stage < nFluidStages; ++stage)
        {
            if (cartesianOperators)
            {
                #include "UEqnCartesian.H"
                #include "pEqnCartesian.H"
            }
            else
            {
                #include "UEqn.H"
                #include "pEqn.H"
            }
            #include "moveStageParticles.H"
        }

        #include "moveParticles.H"

        if (coupling.fluid())
        {
            driving->write(U);
        }

        runTime.write();
        #include "writeParticles.H"

        runTime.printExecutionTime(Info);

        #include "reportProgress.H"
        section(8);
    }

    #include "reportTiming.H"
    if (immersed)
    {
        ibm.writeTiming(Info);
    }
    if (particles.valid())
    {
        particles->writeTiming(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
