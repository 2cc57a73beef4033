// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Namespace
    Foam::demLanes

Description
    Several doubles at once for the DEM's vector kernels (x86-64): four
    lanes with AVX2 (demLanes::avx2) and eight with AVX-512 F, DQ, VL
    (demLanes::avx512), each a class of the same static operations on its
    lane type V and mask type M, compiled under its instruction set
    (target pragmas), with contraction off: every operation is the
    correctly rounded one of the scalar code (no fused multiply-add), so a
    kernel written over the lanes gives the bits of the scalar loop.

    Code written once over a lanes class Ln (a contact law's laneForce, the
    kernels of demContacts and demIntegrator) runs with the lanes of the
    kernel that inlines it: the kernels are flattened, so that the
    operations, which carry their instruction set, inline into them
    whatever the code between has.

    isa, lanes(), cpuHas() and widest() choose at run time: the kernels the
    CPU has, the widest of them.

Usage
    \verbatim
    const demLanes::isa k = demLanes::widest();     // avx512, avx2, none
    const int L = demLanes::lanes(k);               // 8, 4, 0

    template<class Ln>
    void twice(const typename Ln::V& a, typename Ln::V& b)
    {
        b = Ln::add(a, a);
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demLanes_H
#define demLanes_H

#if defined(__x86_64__) && defined(__GNUC__)
    #define DEM_LANES 1
    #include <immintrin.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demLanes
{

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
    #ifdef DEM_LANES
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


#ifdef DEM_LANES

// Four lanes: AVX2, masks as vectors
#pragma GCC push_options
#pragma GCC target("avx2")
#pragma GCC optimize("fp-contract=off")

struct avx2
{
    typedef __m256d V;
    typedef __m256d M;
    struct Row { V lo, hi; };
    static const int L = 4;

    static inline V add(V a, V b) { return _mm256_add_pd(a, b); }
    static inline V sub(V a, V b) { return _mm256_sub_pd(a, b); }
    static inline V mul(V a, V b) { return _mm256_mul_pd(a, b); }
    static inline V div(V a, V b) { return _mm256_div_pd(a, b); }
    static inline V vsqrt(V a) { return _mm256_sqrt_pd(a); }
    static inline M lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
    static inline M gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
    static inline M mxor(M a, M b) { return _mm256_xor_pd(a, b); }
    static inline M mor(M a, M b) { return _mm256_or_pd(a, b); }
    static inline int bits(M m) { return _mm256_movemask_pd(m); }
    static inline V dup(double a) { return _mm256_set1_pd(a); }
    static inline V zero() { return _mm256_setzero_pd(); }

    //- m ? a : b per lane
    static inline V select(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }

    //- (a < b) ? a : b and (a > b) ? a : b: Foam::min and Foam::max
    static inline V vmin(V a, V b) { return _mm256_min_pd(a, b); }
    static inline V vmax(V a, V b) { return _mm256_max_pd(a, b); }

    static inline V neg(V a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
    static inline V vabs(V a)
    {
        return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a);
    }

    //- a & b and a ^ b, in the order of Foam::vector's
    static inline V dot(const V a[3], const V b[3])
    {
        return add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
    }

    static inline void cross(const V a[3], const V b[3], V c[3])
    {
        c[0] = sub(mul(a[1], b[2]), mul(a[2], b[1]));
        c[1] = sub(mul(a[2], b[0]), mul(a[0], b[2]));
        c[2] = sub(mul(a[0], b[1]), mul(a[1], b[0]));
    }

    //- Columns of four rows
    static inline void transpose(V r0, V r1, V r2, V r3, V c[4])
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
    static inline void rows(const double* const p[L], V c[n])
    {
        const __m256i m =
            _mm256_set_epi64x(n > 3 ? -1 : 0, n > 2 ? -1 : 0, -1, -1);
        V r[4];
        for (int l = 0; l < L; ++l)
        {
            r[l] =
                n == 4 ? _mm256_loadu_pd(p[l]) : _mm256_maskload_pd(p[l], m);
        }
        V t[4];
        transpose(r[0], r[1], r[2], r[3], t);
        for (int k = 0; k < n; ++k)
        {
            c[k] = t[k];
        }
    }

    //- Rows of a lane's eight columns
    static inline void toRows(const V c[8], Row r[L])
    {
        V lo[4], hi[4];
        transpose(c[0], c[1], c[2], c[3], lo);
        transpose(c[4], c[5], c[6], c[7], hi);
        for (int l = 0; l < L; ++l)
        {
            r[l] = Row{lo[l], hi[l]};
        }
    }

    //- Add a row to the eight doubles at a
    static inline void addRow(double* a, const Row& r)
    {
        _mm256_storeu_pd(a, add(_mm256_loadu_pd(a), r.lo));
        _mm256_storeu_pd(a + 4, add(_mm256_loadu_pd(a + 4), r.hi));
    }
};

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

struct avx512
{
    typedef __m512d V;
    typedef __mmask8 M;
    typedef __m512d Row;
    static const int L = 8;

    static inline V add(V a, V b) { return _mm512_add_pd(a, b); }
    static inline V sub(V a, V b) { return _mm512_sub_pd(a, b); }
    static inline V mul(V a, V b) { return _mm512_mul_pd(a, b); }
    static inline V div(V a, V b) { return _mm512_div_pd(a, b); }
    static inline V vsqrt(V a) { return _mm512_sqrt_pd(a); }
    static inline M lt(V a, V b)
    {
        return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ);
    }
    static inline M gt(V a, V b)
    {
        return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ);
    }
    static inline M mxor(M a, M b) { return M(a ^ b); }
    static inline M mor(M a, M b) { return M(a | b); }
    static inline int bits(M m) { return m; }
    static inline V dup(double a) { return _mm512_set1_pd(a); }
    static inline V zero() { return _mm512_setzero_pd(); }

    //- m ? a : b per lane
    static inline V select(M m, V a, V b)
    {
        return _mm512_mask_blend_pd(m, b, a);
    }

    //- (a < b) ? a : b and (a > b) ? a : b: Foam::min and Foam::max
    static inline V vmin(V a, V b) { return _mm512_min_pd(a, b); }
    static inline V vmax(V a, V b) { return _mm512_max_pd(a, b); }

    static inline V neg(V a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
    static inline V vabs(V a)
    {
        return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a);
    }

    //- a & b and a ^ b, in the order of Foam::vector's
    static inline V dot(const V a[3], const V b[3])
    {
        return add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
    }

    static inline void cross(const V a[3], const V b[3], V c[3])
    {
        c[0] = sub(mul(a[1], b[2]), mul(a[2], b[1]));
        c[1] = sub(mul(a[2], b[0]), mul(a[0], b[2]));
        c[2] = sub(mul(a[0], b[1]), mul(a[1], b[0]));
    }

    //- n doubles from q in a row of four (masked: none reads past)
    template<int n>
    static inline __m256d load(const double* q)
    {
        return
            n == 4
          ? _mm256_loadu_pd(q)
          : _mm256_maskz_loadu_pd((1 << n) - 1, q);
    }

    //- Columns of rows of n doubles from p[l]
    template<int n>
    static inline void rows(const double* const p[L], V c[n])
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
    static inline void toRows(const V c[8], Row r[L])
    {
        V t[8], u[8];
        for (int k = 0; k < 4; ++k)
        {
            t[2*k] = _mm512_unpacklo_pd(c[2*k], c[2*k + 1]);
            t[2*k + 1] = _mm512_unpackhi_pd(c[2*k], c[2*k + 1]);
        }
        // 128-bit blocks: u[0, 1] from t[0], t[2]; u[2, 3] from t[4], t[6];
        // odd rows likewise from t[1, 3, 5, 7]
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

    //- Add a row to the eight doubles at a
    static inline void addRow(double* a, const Row& r)
    {
        _mm512_storeu_pd(a, add(_mm512_loadu_pd(a), r));
    }

    //- Lanes from the elements of a and b given (>= 8: of b)
    static inline V pick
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
    static inline void loadVectors(const double* p, V c[3])
    {
        const V A = _mm512_loadu_pd(p);
        const V B = _mm512_loadu_pd(p + 8);
        const V C = _mm512_loadu_pd(p + 16);
        c[0] =
            pick(pick(A, B, 0, 3, 6, 9, 12, 15, 0, 0), C, 0, 1, 2, 3, 4, 5, 10, 13);
        c[1] =
            pick(pick(A, B, 1, 4, 7, 10, 13, 0, 0, 0), C, 0, 1, 2, 3, 4, 8, 11, 14);
        c[2] =
            pick(pick(A, B, 2, 5, 8, 11, 14, 0, 0, 0), C, 0, 1, 2, 3, 4, 9, 12, 15);
    }

    //- Eight consecutive vectors to p from their components
    static inline void storeVectors(double* p, const V c[3])
    {
        const V X = c[0], Y = c[1], Z = c[2];
        _mm512_storeu_pd
        (
            p,
            pick(pick(X, Y, 0, 8, 0, 1, 9, 0, 2, 10), Z, 0, 1, 8, 3, 4, 9, 6, 7)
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
};

#pragma GCC pop_options
#pragma GCC diagnostic pop

#endif

} // End namespace demLanes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
