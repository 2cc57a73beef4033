// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    platformTuning: allocator settings (glibc), MPI transport (Open MPI)
\*---------------------------------------------------------------------------*/

#include "platformTuning.H"
#include <cstdlib>              // defines __GLIBC__ where it applies

#if defined(__GLIBC__)
#include <malloc.h>
#endif

void Foam::platformTuning::keepLargeAllocations()
{
#if defined(__GLIBC__)
    // All blocks from the heap (glibc caps M_MMAP_THRESHOLD at 32 MiB, less
    // than one vector field of 128^3 cells), and free heap kept for reuse
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
#endif
}


void Foam::platformTuning::preferSharedMemoryCopy()
{
    // Not overwriting: the user's choice wins
    ::setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
}


// ************************************************************************* //
