// SPDX-License-Identifier: GPL-3.0-or-later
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

    Each stage reads, in the stage loop of main, top to bottom:
      - explicitTerms.H:  the explicit terms of u^(k-1);
      - forcing.H:        the explicit predictor u~, the immersed-boundary
                          and fringe forcing;
      - momentum.H:       the momentum step;
      - projection.H:     the pressure projection;
      - stageParticles.H: free spheres, their particle equation and the
                          DEM substeps of the stage (particleCoupling).
    Spheres with given motion move once per step (stepParticles.H).
    Before anything of a step is written, checkStep.H stops the run with a
    FatalError if the step went wrong: a velocity not finite, a Courant
    number above twice maxCo and sqrt(3) (with a fixed or an adjusted
    step), a forcing
    residual above twice the flow's velocity scale, a pressure not finite
    (at write times), a sphere's kernel support in the fringe region; the cloud checks its particles after every evolve (demCloud).  Each
    stage part runs OpenFOAM's generic fvm/fvc operators, or, with
    'operators cartesian', the same equations on the grid's (i,j,k)
    structure with direct FFT Helmholtz and Poisson solves
    (src/fluid/cartesianStage): the same results to round-off, several
    times faster.  constant/couplingProperties chooses what is solved:
    fluid, dem, fixedBed or coupled (couplingMode.H).  The log ends with
    the wall time of each part of a step.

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
                              // (default 1e-6 of the first deltaT); a step
                              // whose Courant number exceeds max(2 maxCo,
                              // sqrt(3)) stops it too
    progressInterval 10;      // steps between progress lines
    \endverbatim

    constant/transportProperties: nu; constant/drivingForceProperties: see
    drivingForce.H.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cartesianGrid.H"
#include "processorBoxes.H"
#include "drivingForce.H"
#include "lowStorageRK3.H"
#include "cartesianStage.H"
#include "checkedInput.H"
#include "clockTime.H"
#include "partTimers.H"
#include "platformTuning.H"
#include "immersedBoundary.H"
#include "particleCoupling.H"
#include "couplingMode.H"
#include "fringeRegion.H"
#include "runGuard.H"
#include "messagePrecision.H"
#include "OStringStream.H"
#include <functional>
#include "writeTimes.H"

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
    messagePrecision::set();    // the Time set them to writePrecision
    #include "createMesh.H"
    #include "createRK3Controls.H"
    #include "createFields.H"
    #include "createTimers.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        messagePrecision::set();    // after a re-read of controlDict
        #include "readRK3Controls.H"
        #include "setRK3DeltaT.H"

        ++runTime;
        snapToWrittenTime(runTime);

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "timeOutsideStages.H"

        for (label stage = 0; stage < nFluidStages; ++stage)
        {
            #include "explicitTerms.H"
            #include "forcing.H"
            #include "momentum.H"
            #include "projection.H"
            #include "stageParticles.H"
        }

        #include "stepParticles.H"
        #include "checkStep.H"
        #include "write.H"
        #include "reportProgress.H"
    }

    #include "reportTiming.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
