// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Namespace
    Foam::dem

Description
    The records the parts of demCloud pass to each other: what a contact
    needs of a particle besides its position and velocity (contactState),
    what contacts give a particle (contactEnd), the order of the contact
    sums (sortKey), a pair's data (pairData) and a candidate pair as the
    contact loop takes it (contactJob).  The vector kernels load them as
    rows of doubles (demLanes.H checks the layouts).

Usage
    \verbatim
    dem::contactState cs{U, omega, 0, 0};   // rest: {zero, zero, 0, 0}
    dem::contactEnd a{};                    // a.v[0-2] force, [3-5] torque,
                                            // [6, 7] damping rates
    dem::contactJob job{&xj, &Uj, &cj, &pair, i, j};
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demTypes_H
#define demTypes_H

#include "vector.H"
#include "label.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dem
{

//- What a contact needs of a particle besides its position and velocity,
//  refreshed every substep (one cache line)
struct contactState
{
    //- Velocity and spin predicted to the end of the substep
    vector Up;
    vector omegaP;

    //- Sum over the last contacts of c_n/m and of 3.5 c_t/m [1/s]
    scalar dampN;
    scalar dampT;
};

//- What contacts give a particle: force (0-2), torque (3-5), normal and
//  tangential damping rates (6, 7); one cache line, summed component by
//  component
struct contactEnd
{
    scalar v[8];
};

//- The order of the contact sums: a particle's key is its cell of the
//  global grid (cells >= cutoff) at the last rebuild, then its id, then
//  the periodic image (13: none); a pair's key is the smaller key of its
//  ends, then the larger
typedef std::uint64_t sortKey;

//- A pair's data needed only when it is in reach of contact
struct pairData
{
    //- Do the ends receive the force (mobile and owned)?
    bool toI;
    bool toJ;

    //- Effective mass, dashpot coefficients (contactModel::damping),
    //  radii, inverse masses of the ends
    scalar mEff;
    scalar cn;
    scalar ct;
    scalar ri;
    scalar rj;
    scalar invMi;
    scalar invMj;

    //- Share of the contact count (a ghost's owner counts the rest)
    scalar share;
};

//- A candidate pair, as the contact loop and its vector kernel take it:
//  the owned end i, the far end j (-1: a ghost), where the far end's
//  state and the pair's data are (valid until the next search of
//  candidates: the arrays do not move between rebuilds)
struct contactJob
{
    const vector* xj;
    const vector* Uj;
    const contactState* cj;
    const pairData* d;
    label i;
    label j;
};

} // End namespace dem
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
