// SPDX-License-Identifier: GPL-3.0-or-later
// Where the wall-clock time of the steps went: the parts of a step, then
// the immersed boundaries', the particle equation's and the DEM's own parts
timers.write
(
    Info, progressStep, returnReduce(mesh.nCells(), sumOp<label>())
);
if (immersed)
{
    ibm.writeTiming(Info);
    particleEqn.writeTiming(Info);
}
if (particles.valid())
{
    particles->diagnostics().writeTiming(Info);
}
