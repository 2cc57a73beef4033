/*---------------------------------------------------------------------------*\
Description
    The project's one compatibility point with the platform.

    keepLargeAllocations(): OpenFOAM creates and frees field temporaries of
    many MB in every Runge-Kutta stage.  glibc serves such blocks with mmap
    and returns them to the system at once, so each new temporary faults in
    fresh zeroed pages (a third of the time of an FFT Poisson solve at
    128^3).  Raising the mmap and trim thresholds keeps them in the heap for
    reuse.  Elsewhere than glibc it does nothing.

Usage
    \verbatim
    #include "platformTuning.H"
    platformTuning::keepLargeAllocations();     // once, at start-up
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
}
}

#endif

// ************************************************************************* //
