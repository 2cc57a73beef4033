// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Description
    The project's one compatibility point with the platform.

    keepLargeAllocations(): OpenFOAM creates and frees field temporaries of
    many MB in every Runge-Kutta stage.  glibc serves such blocks with mmap
    and returns them to the system at once, so each new temporary faults in
    fresh zeroed pages (a third of the time of an FFT Poisson solve at
    128^3).  Raising the mmap and trim thresholds keeps them in the heap for
    reuse.  Elsewhere than glibc it does nothing.

    preferSharedMemoryCopy(), before MPI starts (it reads its settings
    then): Open MPI's shared-memory transport (btl vader, Open MPI 4) moves
    a message above its eager limit (4 kB) by default with a single copy,
    a system call into the other process (CMA, process_vm_readv).  The
    DEM's ghost refresh sends such a message each way at every substep
    (about 70 kB at 10^4 particles on 2 ranks).  Copied in and out through
    the shared segment instead, demFoam at 2 ranks ran 10% faster on the
    2-core machines here (minimum of 5 runs: 30.1 -> 27.2 ns per
    particle-substep); the fluid step was the same either way (190-202 ns
    per cell-step at 128x64x64, 2 ranks).  It sets
    OMPI_MCA_btl_vader_single_copy_mechanism=none unless the variable is
    set: the user's choice (the environment, or mpirun --mca
    btl_vader_single_copy_mechanism cma) stays.  Other MPI libraries
    ignore the variable.

Usage
    \verbatim
    #include "platformTuning.H"
    platformTuning::keepLargeAllocations();     // once, at start-up
    platformTuning::preferSharedMemoryCopy();   // before setRootCase.H
    \endverbatim

SourceFiles
    platformTuning.C

\*---------------------------------------------------------------------------*/

#ifndef platformTuning_H
#define platformTuning_H

namespace Foam
{
namespace platformTuning
{
    void keepLargeAllocations();
    void preferSharedMemoryCopy();
}
}

#endif

// ************************************************************************* //
