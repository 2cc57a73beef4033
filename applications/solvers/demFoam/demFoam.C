// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    demFoam

Description
    DEM-only run of a soft-sphere cloud (no fluid is solved): bed
    generation.  The mesh serves only as the domain and grid (walls in
    non-periodic directions, periodic directions, processor boxes).  The
    particles (demCloud) are read from the start time or created by
    initialParticles; each time step advances them by deltaT in substeps.
    The state is written at write times; the run ends at endTime or when
    the settle criterion holds, and then writes the bed, at rest, as the
    initial particle state of the case (settleControl.H).

Usage
    \verbatim
    blockMesh
    demFoam                         // cloud 'particles'
    demFoam -cloud beads
    decomposePar && mpirun -np 2 demFoam -parallel && reconstructPar
    foamToVTK                       // VTK/lagrangian/<cloudName>
    demFoam -relocate               // the state of the start time
                                    // rewritten on this case's mesh
    \endverbatim

    -relocate reads the particle state of the start time, checks it and
    writes it again on this case's mesh, then stops: a state written on
    another mesh (a bed settled on a coarse mesh of its own and copied into
    the flow case) is then one that decomposePar, reconstructPar and
    foamToVTK can place.  The solvers read the centres, so the run is the
    same either way.

    constant/<cloudName>Properties: see demCloud.H, contactModel.H,
    linearSpringDashpot.H, initialParticles.H and settleControl.H.
    system/controlDict: the usual entries; deltaT is the step the
    substeps divide (with nSubSteps auto it sets how many).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demCloud.H"
#include "settleControl.H"
#include "platformTuning.H"
#include "writeTimes.H"
#include "messagePrecision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM-only run of a soft-sphere cloud: settles a bed of particles."
    );
    argList::addOption("cloud", "name", "Cloud name (default: particles)");
    argList::addBoolOption
    (
        "relocate",
        "Write the particle state of the start time on this case's mesh"
        " (a state written on another mesh) and stop"
    );

    platformTuning::keepLargeAllocations();
    platformTuning::preferSharedMemoryCopy();

    #include "setRootCase.H"
    #include "createTime.H"
    messagePrecision::set();    // the Time set them to writePrecision
    #include "createMesh.H"
    #include "createCloud.H"
    #include "relocate.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        messagePrecision::set();    // after a re-read of controlDict
        ++runTime;
        snapToWrittenTime(runTime);     // a restart continues to the last bit

        Info<< "Time = " << runTime.timeName() << nl << endl;

        dem.evolve(runTime.deltaTValue());

        #include "write.H"

        runTime.printExecutionTime(Info);
    }

    dem.diagnostics().writeTiming(Pout);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
