// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    demExternalForceTest

Description
    Test driver of the external force and torque of demCloud, the path the
    hydrodynamic coupling will use (tests/unit/dem/test_externalForce.py builds
    and runs it).  Before every step it sets, through
    demCloud::externalForce() and externalTorque(), the force (k + 1) F and
    the torque (k + 1) T on the particle of id k (so that a value reaching
    the wrong particle shows), then advances the cloud by deltaT as demFoam
    does (without the settle control) and writes the state at write times.

Usage
    \verbatim
    blockMesh
    demExternalForceTest -force '(1.5 0 -1)' -torque '(0.1 -0.2 0.3)'
    mpirun -np 2 demExternalForceTest -force '(1.5 0 -1)' -parallel
    \endverbatim

    F and T default to zero; the case is a demFoam case (see demCloud.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Test driver: a DEM cloud under the external force (k + 1) F and"
        " torque (k + 1) T on the particle of id k."
    );
    argList::addOption("force", "vector", "F [N] (default: zero)");
    argList::addOption("torque", "vector", "T [N m] (default: zero)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const vector F(args.getOrDefault<vector>("force", Zero));
    const vector T(args.getOrDefault<vector>("torque", Zero));

    demCloud dem(mesh);

    Info<< "External force (k + 1) " << F << " N and torque (k + 1) " << T
        << " N m on the particle of id k" << nl
        << "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // In the order of id(), which evolve() may change
        const labelList& id = dem.particles().id();
        vectorField& fExt = dem.externalForce();
        vectorField& tExt = dem.externalTorque();
        forAll(id, i)
        {
            fExt[i] = (1 + id[i])*F;
            tExt[i] = (1 + id[i])*T;
        }

        dem.evolve(runTime.deltaTValue());

        runTime.write();
        dem.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
