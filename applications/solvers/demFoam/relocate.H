// SPDX-License-Identifier: GPL-3.0-or-later
// -relocate: the state of the start time written again on this mesh
if (args.found("relocate"))
{
    dem.writeState();
    Info<< "relocate: " << returnReduce(dem.particles().size(), sumOp<label>())
        << " particles of time "
        << runTime.timeName() << " written on this mesh" << nl << endl;
    return 0;
}
