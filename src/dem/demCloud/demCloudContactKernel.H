/*---------------------------------------------------------------------------*\
Description
    demCloud: the contact law of linearSpringDashpot for several pairs at
    once, four with AVX2 and eight with AVX-512 (x86-64), bit for bit the
    arithmetic of the scalar loop (demCloud::pairForces,
    contactModel::substepForce and linearSpringDashpot::law): the same
    operations in the same order, each correctly rounded in all, no fused
    multiply-add (contraction is off: AVX-512 has fused instructions), and
    the branches as selections of lanes.  Only the rare branches (a
    contact beginning or ending within the substep, the damping limiter)
    are computed when a lane needs them.  Denominators of lanes not
    selected are replaced by 1: floating-point traps stay quiet.

    The far ends come through pointers (owned or ghost).  Each contact's
    ends are added to the sums of its mobile owned particles, lane after
    lane in the order of the pairs, as the scalar loop adds them: the same
    sums in the same order, eight components at once.

    The kernel is written once (demCloudContactKernelBody.H), for each
    instruction set under its target.  demCloud's 'vectorise' chooses:
    the widest the CPU has (yes), avx2, or none (the scalar loop for every
    pair).

Usage
    \verbatim
    const label L = demKernel::lanes(demKernel::widest());
    contactJob job[L] = ...;        // L = 8: avx512, 4: avx2
    demKernel::avx512::contactKernel(job, x, U, cs, acc, dt, range, kn, muC);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demCloudContactKernel_H
#define demCloudContactKernel_H

#include "demCloud.H"
#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__)
    #define DEM_CONTACT_KERNEL 1
    #include <immintrin.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demKernel
{

//- One pair for the kernel (demCloud::contactJob)
typedef demCloud::contactJob contactJob;

//- The kernels: none (the scalar loop), four lanes, eight lanes
enum class isa { none, avx2, avx512 };

//- Lanes of a kernel
inline int lanes(const isa k)
{
    return k == isa::avx512 ? 8 : k == isa::avx2 ? 4 : 0;
}

//- Does this CPU run the kernel?
inline bool cpuHas(const isa k)
{
    #ifdef DEM_CONTACT_KERNEL
    switch (k)
    {
        case isa::avx512:
            return
                __builtin_cpu_supports("avx512f")
             && __builtin_cpu_supports("avx512dq")
             && __builtin_cpu_supports("avx512vl");
        case isa::avx2:
            return __builtin_cpu_supports("avx2");
        default:
            return true;
    }
    #else
    return k == isa::none;
    #endif
}

//- The widest kernel of this CPU
inline isa widest()
{
    return
        cpuHas(isa::avx512) ? isa::avx512
      : cpuHas(isa::avx2) ? isa::avx2
      : isa::none;
}


#ifdef DEM_CONTACT_KERNEL

// The rows loaded below: four doubles from the start of these members
static_assert
(
    sizeof(demCloud::contactState) == 8*sizeof(double)
 && offsetof(demCloud::contactState, dampT) == 7*sizeof(double),
    "contactState: Up, omegaP, dampN, dampT packed"
);
static_assert
(
    offsetof(demCloud::pairData, rj)
 == offsetof(demCloud::pairData, cn) + 3*sizeof(double)
 && offsetof(demCloud::pairData, invMj)
 == offsetof(demCloud::pairData, invMi) + sizeof(double),
    "pairData: cn, ct, ri, rj and invMi, invMj consecutive"
);
static_assert
(
    sizeof(demCloud::contactEnd) == 8*sizeof(double),
    "contactEnd: eight doubles"
);

#define DEM_INLINE __attribute__((always_inline)) static inline

// Four lanes: AVX2, masks as vectors
#pragma GCC push_options
#pragma GCC target("avx2")
#pragma GCC optimize("fp-contract=off")
namespace avx2
{

typedef __m256d V;
typedef __m256d M;
struct Row { V lo, hi; };
static const int L = 4;

DEM_INLINE V add(V a, V b) { return _mm256_add_pd(a, b); }
DEM_INLINE V sub(V a, V b) { return _mm256_sub_pd(a, b); }
DEM_INLINE V mul(V a, V b) { return _mm256_mul_pd(a, b); }
DEM_INLINE V div(V a, V b) { return _mm256_div_pd(a, b); }
DEM_INLINE V vsqrt(V a) { return _mm256_sqrt_pd(a); }
DEM_INLINE M lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
DEM_INLINE M gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
DEM_INLINE M mxor(M a, M b) { return _mm256_xor_pd(a, b); }
DEM_INLINE M mor(M a, M b) { return _mm256_or_pd(a, b); }
DEM_INLINE int bits(M m) { return _mm256_movemask_pd(m); }
DEM_INLINE V dup(double a) { return _mm256_set1_pd(a); }
DEM_INLINE V zero() { return _mm256_setzero_pd(); }

//- m ? a : b per lane
DEM_INLINE V select(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }

//- (a < b) ? a : b and (a > b) ? a : b: Foam::min and Foam::max
DEM_INLINE V vmin(V a, V b) { return _mm256_min_pd(a, b); }
DEM_INLINE V vmax(V a, V b) { return _mm256_max_pd(a, b); }

DEM_INLINE V neg(V a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
DEM_INLINE V vabs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }

//- Columns of four rows
DEM_INLINE void transpose(V r0, V r1, V r2, V r3, V c[4])
{
    const V t0 = _mm256_unpacklo_pd(r0, r1);
    const V t1 = _mm256_unpackhi_pd(r0, r1);
    const V t2 = _mm256_unpacklo_pd(r2, r3);
    const V t3 = _mm256_unpackhi_pd(r2, r3);
    c[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    c[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

//- Columns of rows of n doubles from p[l] (masked: none reads past)
template<int n>
DEM_INLINE void rows(const double* const p[L], V c[n])
{
    const __m256i m =
        _mm256_set_epi64x(n > 3 ? -1 : 0, n > 2 ? -1 : 0, -1, -1);
    V r[4];
    for (int l = 0; l < L; ++l)
    {
        r[l] = n == 4 ? _mm256_loadu_pd(p[l]) : _mm256_maskload_pd(p[l], m);
    }
    V t[4];
    transpose(r[0], r[1], r[2], r[3], t);
    for (int k = 0; k < n; ++k)
    {
        c[k] = t[k];
    }
}

//- Rows of a lane's eight columns
DEM_INLINE void toRows(const V c[8], Row r[L])
{
    V lo[4], hi[4];
    transpose(c[0], c[1], c[2], c[3], lo);
    transpose(c[4], c[5], c[6], c[7], hi);
    for (int l = 0; l < L; ++l)
    {
        r[l] = Row{lo[l], hi[l]};
    }
}

//- Add a contact's end to a sum
DEM_INLINE void addRow(double* a, const Row& r)
{
    _mm256_storeu_pd(a, add(_mm256_loadu_pd(a), r.lo));
    _mm256_storeu_pd(a + 4, add(_mm256_loadu_pd(a + 4), r.hi));
}

#include "demCloudContactKernelBody.H"

} // End namespace avx2
#pragma GCC pop_options


// Eight lanes: AVX-512 (F, DQ, VL), masks in mask registers.  GCC 12's
// headers pass undefined vectors as the unused operand of unmasked
// operations, which -Wuninitialized reports (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC push_options
#pragma GCC target("avx2,avx512f,avx512dq,avx512vl")
#pragma GCC optimize("fp-contract=off")
namespace avx512
{

typedef __m512d V;
typedef __mmask8 M;
typedef __m512d Row;
static const int L = 8;

DEM_INLINE V add(V a, V b) { return _mm512_add_pd(a, b); }
DEM_INLINE V sub(V a, V b) { return _mm512_sub_pd(a, b); }
DEM_INLINE V mul(V a, V b) { return _mm512_mul_pd(a, b); }
DEM_INLINE V div(V a, V b) { return _mm512_div_pd(a, b); }
DEM_INLINE V vsqrt(V a) { return _mm512_sqrt_pd(a); }
DEM_INLINE M lt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
DEM_INLINE M gt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
DEM_INLINE M mxor(M a, M b) { return M(a ^ b); }
DEM_INLINE M mor(M a, M b) { return M(a | b); }
DEM_INLINE int bits(M m) { return m; }
DEM_INLINE V dup(double a) { return _mm512_set1_pd(a); }
DEM_INLINE V zero() { return _mm512_setzero_pd(); }

//- m ? a : b per lane
DEM_INLINE V select(M m, V a, V b) { return _mm512_mask_blend_pd(m, b, a); }

//- (a < b) ? a : b and (a > b) ? a : b: Foam::min and Foam::max
DEM_INLINE V vmin(V a, V b) { return _mm512_min_pd(a, b); }
DEM_INLINE V vmax(V a, V b) { return _mm512_max_pd(a, b); }

DEM_INLINE V neg(V a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
DEM_INLINE V vabs(V a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }

//- n doubles from q in a row of four (masked: none reads past)
template<int n>
DEM_INLINE __m256d load(const double* q)
{
    return n == 4 ? _mm256_loadu_pd(q) : _mm256_maskz_loadu_pd((1 << n) - 1, q);
}

//- Columns of rows of n doubles from p[l]
template<int n>
DEM_INLINE void rows(const double* const p[L], V c[n])
{
    V a[4];
    for (int k = 0; k < 4; ++k)
    {
        // Rows k and k + 4 side by side
        a[k] =
            _mm512_insertf64x4
            (
                _mm512_zextpd256_pd512(load<n>(p[k])),
                load<n>(p[k + 4]),
                1
            );
    }
    const V t0 = _mm512_unpacklo_pd(a[0], a[1]);
    const V t1 = _mm512_unpackhi_pd(a[0], a[1]);
    const V t2 = _mm512_unpacklo_pd(a[2], a[3]);
    const V t3 = _mm512_unpackhi_pd(a[2], a[3]);
    const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    const V col[4] =
    {
        _mm512_permutex2var_pd(t0, even, t2),
        _mm512_permutex2var_pd(t1, even, t3),
        _mm512_permutex2var_pd(t0, odd, t2),
        _mm512_permutex2var_pd(t1, odd, t3)
    };
    for (int k = 0; k < n; ++k)
    {
        c[k] = col[k];
    }
}

//- Rows of a lane's eight columns
DEM_INLINE void toRows(const V c[8], Row r[L])
{
    V t[8], u[8];
    for (int k = 0; k < 4; ++k)
    {
        t[2*k] = _mm512_unpacklo_pd(c[2*k], c[2*k + 1]);
        t[2*k + 1] = _mm512_unpackhi_pd(c[2*k], c[2*k + 1]);
    }
    // 128-bit blocks: u[0, 1] from t[0], t[2]; u[2, 3] from t[4], t[6]; odd
    // rows likewise from t[1, 3, 5, 7]
    for (int o = 0; o < 2; ++o)
    {
        u[o] = _mm512_shuffle_f64x2(t[o], t[o + 2], 0x88);
        u[o + 2] = _mm512_shuffle_f64x2(t[o], t[o + 2], 0xdd);
        u[o + 4] = _mm512_shuffle_f64x2(t[o + 4], t[o + 6], 0x88);
        u[o + 6] = _mm512_shuffle_f64x2(t[o + 4], t[o + 6], 0xdd);
    }
    for (int o = 0; o < 2; ++o)
    {
        r[o] = _mm512_shuffle_f64x2(u[o], u[o + 4], 0x88);
        r[o + 4] = _mm512_shuffle_f64x2(u[o], u[o + 4], 0xdd);
        r[o + 2] = _mm512_shuffle_f64x2(u[o + 2], u[o + 6], 0x88);
        r[o + 6] = _mm512_shuffle_f64x2(u[o + 2], u[o + 6], 0xdd);
    }
}

//- Add a contact's end to a sum
DEM_INLINE void addRow(double* a, const Row& r)
{
    _mm512_storeu_pd(a, add(_mm512_loadu_pd(a), r));
}

#include "demCloudContactKernelBody.H"

//- Lanes from the elements of a and b given (>= 8: of b)
DEM_INLINE V pick
(
    const V a, const V b,
    int e0, int e1, int e2, int e3, int e4, int e5, int e6, int e7
)
{
    return
        _mm512_permutex2var_pd
        (
            a, _mm512_set_epi64(e7, e6, e5, e4, e3, e2, e1, e0), b
        );
}

//- The components of eight consecutive vectors from p
DEM_INLINE void loadVectors(const double* p, V c[3])
{
    const V A = _mm512_loadu_pd(p);
    const V B = _mm512_loadu_pd(p + 8);
    const V C = _mm512_loadu_pd(p + 16);
    c[0] = pick(pick(A, B, 0, 3, 6, 9, 12, 15, 0, 0), C, 0, 1, 2, 3, 4, 5, 10, 13);
    c[1] = pick(pick(A, B, 1, 4, 7, 10, 13, 0, 0, 0), C, 0, 1, 2, 3, 4, 8, 11, 14);
    c[2] = pick(pick(A, B, 2, 5, 8, 11, 14, 0, 0, 0), C, 0, 1, 2, 3, 4, 9, 12, 15);
}

//- Eight consecutive vectors to p from their components
DEM_INLINE void storeVectors(double* p, const V c[3])
{
    const V X = c[0], Y = c[1], Z = c[2];
    _mm512_storeu_pd
    (
        p, pick(pick(X, Y, 0, 8, 0, 1, 9, 0, 2, 10), Z, 0, 1, 8, 3, 4, 9, 6, 7)
    );
    _mm512_storeu_pd
    (
        p + 8,
        pick(pick(X, Y, 0, 3, 11, 0, 4, 12, 0, 5), Z, 10, 1, 2, 11, 4, 5, 12, 7)
    );
    _mm512_storeu_pd
    (
        p + 16,
        pick(pick(X, Y, 13, 0, 6, 14, 0, 7, 15, 0), Z, 0, 13, 2, 3, 14, 5, 6, 15)
    );
}

//- demCloud::sumForces<kickKickDrift> for the eight mobile particles from
//  i: the same operations per particle.  Their wall ends are those from w
//  on (w advances past them).  Returns the largest squared speed of the
//  eight.
static inline double kickKickDrift
(
    const label i,
    label& w,
    const label nWall,
    const label* wallP,
    const demCloud::contactEnd* wallEnds,
    demCloud::contactEnd* acc,
    demCloud::contactState* cs,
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

} // End namespace avx512
#pragma GCC pop_options
#pragma GCC diagnostic pop

#undef DEM_INLINE

#endif

} // End namespace demKernel
} // End namespace Foam

#endif

// ************************************************************************* //
