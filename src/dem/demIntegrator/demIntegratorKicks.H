// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Description
    demIntegrator: the kicks and the drift of eight particles at once with
    AVX-512 (F, DQ, VL): the operations of demIntegrator::sum<kickKickDrift>
    for each particle, in the same order, correctly rounded, without fused
    multiply-add (contraction is off), so the same bits.

Usage
    \verbatim
    maxSpeed2 = max(maxSpeed2, demIntegratorKicks::avx512::kickKickDrift
    (
        i, w, nWall, wallP, wallEnds, acc, cs, U, omega, x, invMass,
        invInertia, fExt, tExt, h, dt, g
    ));                             // particles i .. i + 7, all mobile
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demIntegratorKicks_H
#define demIntegratorKicks_H

#include "demLanes.H"
#include "demTypes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef DEM_LANES

namespace Foam
{
namespace demIntegratorKicks
{

typedef dem::contactEnd contactEnd;
typedef dem::contactState contactState;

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
    //- demIntegrator::sum<kickKickDrift> for the eight mobile particles from
    //  i: the same operations per particle.  Their wall ends are those from w
    //  on (w advances past them).  Returns the largest squared speed of the
    //  eight.
    __attribute__((flatten)) static double kickKickDrift
    (
        const label i,
        label& w,
        const label nWall,
        const label* wallP,
        const contactEnd* wallEnds,
        contactEnd* acc,
        contactState* cs,
        vector* U,
        vector* omega,
        vector* x,
        const double* invMass,
        const double* invInertia,
        const vector* fExt,
        const vector* tExt,
        const double hS,
        const double dtS,
        const vector& g
    )
    {
        // The sums (the partners', then the walls') as columns; reset
        V a[8];
        {
            V r[8];
            for (int l = 0; l < 8; ++l)
            {
                r[l] = _mm512_loadu_pd(acc[i + l].v);
                _mm512_storeu_pd(acc[i + l].v, zero());
                for (; w < nWall && wallP[w] == i + l; ++w)
                {
                    r[l] = add(r[l], _mm512_loadu_pd(wallEnds[w].v));
                }
            }
            toRows(r, a);
        }
        V F[3] = {a[0], a[1], a[2]};
        V T[3] = {a[3], a[4], a[5]};
        if (fExt)
        {
            V e[3];
            loadVectors(fExt[i].cdata(), e);
            for (int k = 0; k < 3; ++k)
            {
                F[k] = add(F[k], e[k]);
            }
        }
        if (tExt)
        {
            V e[3];
            loadVectors(tExt[i].cdata(), e);
            for (int k = 0; k < 3; ++k)
            {
                T[k] = add(T[k], e[k]);
            }
        }

        // Half kicks of the substep's end and the next substep's start, drift
        const V h = dup(hS);
        const V dt = dup(dtS);
        const V invM = _mm512_loadu_pd(invMass + i);
        const V hI = mul(h, _mm512_loadu_pd(invInertia + i));
        V u[3], om[3], p[3];
        loadVectors(U[i].cdata(), u);
        loadVectors(omega[i].cdata(), om);
        loadVectors(x[i].cdata(), p);
        V col[8];
        for (int k = 0; k < 3; ++k)
        {
            const V dU = mul(h, add(mul(invM, F[k]), dup(g[k])));
            const V dW = mul(hI, T[k]);
            u[k] = add(add(u[k], dU), dU);
            om[k] = add(add(om[k], dW), dW);
            p[k] = add(p[k], mul(dt, u[k]));
            col[k] = add(u[k], dU);
            col[3 + k] = add(om[k], dW);
        }
        col[6] = a[6];
        col[7] = a[7];
        storeVectors(U[i].data(), u);
        storeVectors(omega[i].data(), om);
        storeVectors(x[i].data(), p);
        V r[8];
        toRows(col, r);
        for (int l = 0; l < 8; ++l)
        {
            _mm512_storeu_pd(cs[i + l].Up.data(), r[l]);
        }
        return
            _mm512_reduce_max_pd
            (
                add(add(mul(u[0], u[0]), mul(u[1], u[1])), mul(u[2], u[2]))
            );
    }
};

#pragma GCC pop_options
#pragma GCC diagnostic pop

} // End namespace demIntegratorKicks
} // End namespace Foam

#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
