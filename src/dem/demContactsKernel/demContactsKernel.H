// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Description
    demContacts: the contacts of several pairs at once, four with AVX2 and
    eight with AVX-512 (x86-64), bit for bit the arithmetic of the scalar
    loop (demContacts::evaluate, contactModel::substepForce and the law's
    force): the same operations in the same order, each correctly rounded
    in all, no fused multiply-add (contraction is off: AVX-512 has fused
    instructions), and the branches as selections of lanes.  Only the rare
    branches (a contact beginning or ending within the substep, the
    damping limiter) are computed when a lane needs them.  Denominators of
    lanes not selected are replaced by 1: floating-point traps stay quiet.

    The force comes from the law: a law with a vector kernel (a static
    member hasLaneForce = true) gives laneForce<Ln>(cn, ct, overlap, n,
    uRel, sn, st, F), the lanes version of its force(), written once over a
    lanes class Ln of demLanes.H (linearSpringDashpot.H).  The kernel is
    flattened: the law inlines into it with the kernel's instruction set.
    laneKernel<Law>::select gives the kernel of a lane count, or none for a
    law without laneForce (the scalar loop then takes every pair).

    The far ends come through pointers (owned or ghost).  Each contact's
    ends are added to the sums of its mobile owned particles, lane after
    lane in the order of the pairs, as the scalar loop adds them: the same
    sums in the same order, eight components at once.

    The kernel is written once (demContactsKernelBody.H), for each
    instruction set under its target.

Usage
    \verbatim
    typename demContactsKernel::laneKernel<Law>::type kernel =
        demContactsKernel::laneKernel<Law>::select(8);  // 8, 4; 0: none
    kernel(law, job, x, U, cs, acc, dt, range);         // job[0 .. 7]
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demContactsKernel_H
#define demContactsKernel_H

#include "demLanes.H"
#include "demTypes.H"
#include <cstddef>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demContactsKernel
{

typedef dem::contactJob contactJob;
typedef dem::contactState contactState;
typedef dem::contactEnd contactEnd;

#ifdef DEM_LANES

// The rows loaded below: four doubles from the start of these members
static_assert
(
    sizeof(contactState) == 8*sizeof(double)
 && offsetof(contactState, dampT) == 7*sizeof(double),
    "contactState: Up, omegaP, dampN, dampT packed"
);
static_assert
(
    offsetof(dem::pairData, rj) == offsetof(dem::pairData, cn) + 3*sizeof(double)
 && offsetof(dem::pairData, invMj) == offsetof(dem::pairData, invMi) + sizeof(double),
    "pairData: cn, ct, ri, rj and invMi, invMj consecutive"
);
static_assert
(
    sizeof(contactEnd) == 8*sizeof(double),
    "contactEnd: eight doubles"
);

#pragma GCC push_options
#pragma GCC target("avx2")
#pragma GCC optimize("fp-contract=off")

//- Four lanes
struct avx2
:
    public demLanes::avx2
{
    typedef demLanes::avx2 Ln;
    #include "demContactsKernelBody.H"
};

#pragma GCC pop_options

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC push_options
#pragma GCC target("avx2,avx512f,avx512dq,avx512vl")
#pragma GCC optimize("fp-contract=off")

//- Eight lanes
struct avx512
:
    public demLanes::avx512
{
    typedef demLanes::avx512 Ln;
    #include "demContactsKernelBody.H"
};

#pragma GCC pop_options
#pragma GCC diagnostic pop

#endif


//- The kernel of a law with laneForce (hasLaneForce), for a lane count
template<class Law, bool = Law::hasLaneForce>
struct laneKernel
{
    typedef void (*type)
    (
        const Law&, const contactJob*, const vector*, const vector*,
        const contactState*, contactEnd*, const double, const double
    );

    static const bool available = true;

    static type select(const label nLanes)
    {
        #ifdef DEM_LANES
        return
            nLanes == 8 ? &avx512::contactKernel<Law>
          : nLanes == 4 ? &avx2::contactKernel<Law>
          : nullptr;
        #else
        return nullptr;
        #endif
    }
};


//- A law without laneForce: no kernel
template<class Law>
struct laneKernel<Law, false>
{
    typedef void (*type)
    (
        const Law&, const contactJob*, const vector*, const vector*,
        const contactState*, contactEnd*, const double, const double
    );

    static const bool available = false;

    static type select(const label)
    {
        return nullptr;
    }
};

} // End namespace demContactsKernel
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
