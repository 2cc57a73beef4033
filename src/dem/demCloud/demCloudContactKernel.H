/*---------------------------------------------------------------------------*\
Description
    demCloud: the contact law of linearSpringDashpot for four pairs at once
    (AVX2, x86-64), bit for bit the arithmetic of the scalar loop
    (demCloud::pairForces, contactModel::substepForce and
    linearSpringDashpot::law): the same operations in the same order, each
    correctly rounded in both, no fused multiply-add (the target is avx2
    only), and the branches as selections of lanes.  Only the rare branches
    (a contact beginning or ending within the substep, the damping limiter)
    are computed when a lane needs them.  Denominators of lanes not
    selected are replaced by 1: floating-point traps stay quiet.

    The far ends come through pointers (owned or ghost).  Each contact's
    ends are added to the sums of its mobile owned particles, lane after
    lane in the order of the pairs, as the scalar loop adds them: the same
    sums in the same order, eight components as two vector additions.

    Used only where the CPU has AVX2 (cpuHasAvx2()) and demCloud's
    'vectorise' is on; otherwise the scalar loop does every pair.

Usage
    \verbatim
    contactJob job[4] = ...;
    contactKernel(job, x, U, cs, acc, dt, range, kn, muC);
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

//- One pair for the kernel: the owned end i, the far end j (-1: a ghost)
//  and where the far end's state and the pair's data are
struct contactJob
{
    const vector* xj;
    const vector* Uj;
    const demCloud::contactState* cj;
    const demCloud::pairData* d;
    label i;
    label j;
};

//- Does this CPU run the kernel?
inline bool cpuHasAvx2()
{
    #ifdef DEM_CONTACT_KERNEL
    return __builtin_cpu_supports("avx2");
    #else
    return false;
    #endif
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

#define DEM_AVX2 __attribute__((target("avx2"), always_inline)) static inline

typedef __m256d v4;

DEM_AVX2 v4 add(v4 a, v4 b) { return _mm256_add_pd(a, b); }
DEM_AVX2 v4 sub(v4 a, v4 b) { return _mm256_sub_pd(a, b); }
DEM_AVX2 v4 mul(v4 a, v4 b) { return _mm256_mul_pd(a, b); }
DEM_AVX2 v4 div(v4 a, v4 b) { return _mm256_div_pd(a, b); }
DEM_AVX2 v4 lt(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
DEM_AVX2 v4 gt(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
DEM_AVX2 v4 bxor(v4 a, v4 b) { return _mm256_xor_pd(a, b); }
DEM_AVX2 v4 bor(v4 a, v4 b) { return _mm256_or_pd(a, b); }
DEM_AVX2 v4 dup(double a) { return _mm256_set1_pd(a); }
DEM_AVX2 int lanes(v4 m) { return _mm256_movemask_pd(m); }

//- m ? a : b per lane
DEM_AVX2 v4 select(v4 m, v4 a, v4 b) { return _mm256_blendv_pd(b, a, m); }

//- (a < b) ? a : b and (a > b) ? a : b: Foam::min and Foam::max
DEM_AVX2 v4 vmin(v4 a, v4 b) { return _mm256_min_pd(a, b); }
DEM_AVX2 v4 vmax(v4 a, v4 b) { return _mm256_max_pd(a, b); }

DEM_AVX2 v4 neg(v4 a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
DEM_AVX2 v4 vabs(v4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }

//- Columns of four rows
DEM_AVX2 void transpose(v4 r0, v4 r1, v4 r2, v4 r3, v4 c[4])
{
    const v4 t0 = _mm256_unpacklo_pd(r0, r1);
    const v4 t1 = _mm256_unpackhi_pd(r0, r1);
    const v4 t2 = _mm256_unpacklo_pd(r2, r3);
    const v4 t3 = _mm256_unpackhi_pd(r2, r3);
    c[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    c[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

//- Columns of four rows of four doubles from p[l]
DEM_AVX2 void rows4(const double* const p[4], v4 c[4])
{
    transpose
    (
        _mm256_loadu_pd(p[0]), _mm256_loadu_pd(p[1]),
        _mm256_loadu_pd(p[2]), _mm256_loadu_pd(p[3]), c
    );
}

//- Columns of four rows of two doubles from p[l] (masked loads)
DEM_AVX2 void rows2(const double* const p[4], v4 c[2])
{
    const __m256i m = _mm256_set_epi64x(0, 0, -1, -1);
    v4 t[4];
    transpose
    (
        _mm256_maskload_pd(p[0], m), _mm256_maskload_pd(p[1], m),
        _mm256_maskload_pd(p[2], m), _mm256_maskload_pd(p[3], m), t
    );
    c[0] = t[0];
    c[1] = t[1];
}

//- Add a contact's end (two rows of four) to a sum
DEM_AVX2 void addEnd(double* a, const v4 lo, const v4 hi)
{
    _mm256_storeu_pd(a, add(_mm256_loadu_pd(a), lo));
    _mm256_storeu_pd(a + 4, add(_mm256_loadu_pd(a + 4), hi));
}

//- Components of four vectors (masked loads: none reads past a vector)
DEM_AVX2 void rows3(const vector* const p[4], v4 c[3])
{
    const __m256i m = _mm256_set_epi64x(0, -1, -1, -1);
    v4 t[4];
    transpose
    (
        _mm256_maskload_pd(p[0]->cdata(), m),
        _mm256_maskload_pd(p[1]->cdata(), m),
        _mm256_maskload_pd(p[2]->cdata(), m),
        _mm256_maskload_pd(p[3]->cdata(), m),
        t
    );
    c[0] = t[0];
    c[1] = t[1];
    c[2] = t[2];
}

//- a & b
DEM_AVX2 v4 dot(const v4 a[3], const v4 b[3])
{
    return add(add(mul(a[0], b[0]), mul(a[1], b[1])), mul(a[2], b[2]));
}

//- a ^ b
DEM_AVX2 void cross(const v4 a[3], const v4 b[3], v4 c[3])
{
    c[0] = sub(mul(a[1], b[2]), mul(a[2], b[1]));
    c[1] = sub(mul(a[2], b[0]), mul(a[0], b[2]));
    c[2] = sub(mul(a[0], b[1]), mul(a[1], b[0]));
}

//- dampingScale: h > 0.9 ? 0.9/h : 1
DEM_AVX2 v4 dampingScale(v4 h)
{
    const v4 limit = dup(0.9);
    const v4 over = gt(h, limit);
    const v4 one = dup(1);
    if (!lanes(over))
    {
        return one;
    }
    return select(over, div(limit, select(over, h, one)), one);
}

//- linearSpringDashpot::law
DEM_AVX2 void law
(
    const v4 kn,
    const v4 muC,
    const v4 c,
    const v4 ctc,
    const v4 overlap,
    const v4 n[3],
    const v4 uRel[3],
    const v4 sn,
    const v4 st,
    v4 F[3]
)
{
    const v4 un = dot(uRel, n);
    const v4 fn = add(mul(kn, overlap), mul(mul(sn, c), un));
    const v4 s = mul(neg(st), ctc);
    v4 Ft[3];
    for (int k = 0; k < 3; ++k)
    {
        Ft[k] = mul(s, sub(uRel[k], mul(un, n[k])));
    }
    const v4 cap = mul(muC, vabs(fn));
    const v4 ft2 = dot(Ft, Ft);
    const v4 slide = gt(ft2, mul(cap, cap));
    if (lanes(slide))
    {
        const v4 q =
            div(cap, _mm256_sqrt_pd(select(slide, ft2, dup(1))));
        for (int k = 0; k < 3; ++k)
        {
            Ft[k] = select(slide, mul(Ft[k], q), Ft[k]);
        }
    }
    for (int k = 0; k < 3; ++k)
    {
        F[k] = sub(Ft[k], mul(fn, n[k]));
    }
}


//- The contacts of four pairs added to the sums (demCloud::pairForces's
//  contact and add)
__attribute__((target("avx2")))
static void contactKernel
(
    const contactJob job[4],
    const vector* x,
    const vector* U,
    const demCloud::contactState* cs,
    demCloud::contactEnd* acc,
    const double dtS,
    const double rangeS,
    const double knS,
    const double muCS
)
{
    const v4 dt = dup(dtS);
    const v4 range = dup(rangeS);

    // The ends' states, the pair's data
    v4 xi[3], Ui[3], xj[3], Uj[3];
    v4 ci0[4], ci1[4], cj0[4], cj1[4], d[4], invM[2];
    {
        const vector* pxi[4];
        const vector* pUi[4];
        const vector* pxj[4];
        const vector* pUj[4];
        const double* pci0[4];
        const double* pci1[4];
        const double* pcj0[4];
        const double* pcj1[4];
        const double* pd[4];
        const double* pm[4];
        for (int l = 0; l < 4; ++l)
        {
            const contactJob& b = job[l];
            pxi[l] = x + b.i;
            pUi[l] = U + b.i;
            pxj[l] = b.xj;
            pUj[l] = b.Uj;
            pci0[l] = cs[b.i].Up.cdata();
            pci1[l] = pci0[l] + 4;
            pcj0[l] = b.cj->Up.cdata();
            pcj1[l] = pcj0[l] + 4;
            pd[l] = &b.d->cn;
            pm[l] = &b.d->invMi;
        }
        rows3(pxi, xi);
        rows3(pUi, Ui);
        rows3(pxj, xj);
        rows3(pUj, Uj);
        rows4(pci0, ci0);
        rows4(pci1, ci1);
        rows4(pcj0, cj0);
        rows4(pcj1, cj1);
        rows4(pd, d);
        rows2(pm, invM);
    }
    const v4 cn = d[0];
    const v4 ct = d[1];
    const v4 ri = d[2];
    const v4 rj = d[3];

    // Separation now and at the substep's start, gaps
    v4 r[3], rOld[3];
    for (int k = 0; k < 3; ++k)
    {
        r[k] = sub(xj[k], xi[k]);
        rOld[k] = sub(r[k], mul(dt, sub(Uj[k], Ui[k])));
    }
    const v4 dist = _mm256_sqrt_pd(dot(r, r));
    const v4 rs = add(ri, rj);
    const v4 gap = sub(dist, rs);
    const v4 now = lt(gap, range);

    // oldGap
    const v4 rOld2 = dot(rOld, rOld);
    const v4 reach = add(rs, range);
    const v4 beforeSq = lt(rOld2, mul(reach, reach));
    v4 gapOld = select(beforeSq, neg(range), mul(dup(2), range));
    const v4 crossing = bxor(beforeSq, now);
    if (lanes(crossing))
    {
        const v4 g = sub(_mm256_sqrt_pd(rOld2), rs);
        const v4 exact =
            select
            (
                beforeSq,
                vmin(g, mul(range, dup(1 - 1e-15))),
                vmax(g, range)
            );
        gapOld = select(crossing, exact, gapOld);
    }
    const v4 before = lt(gapOld, range);
    const int active = lanes(bor(now, before));
    if (!active)
    {
        return;
    }

    // Normal, relative velocity at the contact point, damping limiters
    const v4 inv = div(dup(1), dist);
    v4 n[3], w[3], wxn[3], uRel[3];
    for (int k = 0; k < 3; ++k)
    {
        n[k] = mul(inv, r[k]);
    }
    // ci0: Up x, y, z, omegaP x; ci1: omegaP y, z, dampN, dampT
    const v4 wi[3] = {ci0[3], ci1[0], ci1[1]};
    const v4 wj[3] = {cj0[3], cj1[0], cj1[1]};
    for (int k = 0; k < 3; ++k)
    {
        w[k] = add(mul(ri, wi[k]), mul(rj, wj[k]));
    }
    cross(w, n, wxn);
    for (int k = 0; k < 3; ++k)
    {
        uRel[k] = add(sub(ci0[k], cj0[k]), wxn[k]);
    }
    const v4 sn = dampingScale(mul(dt, add(ci1[2], cj1[2])));
    const v4 st = dampingScale(mul(dt, add(ci1[3], cj1[3])));

    // contactModel::substepForce
    const v4 kn = dup(knS);
    const v4 muC = dup(muCS);
    const v4 zero = _mm256_setzero_pd();
    v4 F[3];
    law(kn, muC, cn, ct, sub(range, gap), n, uRel, sn, st, F);
    for (int k = 0; k < 3; ++k)
    {
        F[k] = select(now, F[k], zero);
    }
    const v4 change = bxor(now, before);
    if (lanes(change))
    {
        const v4 one = dup(1);
        const v4 num = select(now, sub(range, gap), sub(range, gapOld));
        const v4 den = select(now, sub(gapOld, gap), sub(gap, gapOld));
        const v4 part = sub(div(num, select(change, den, one)), dup(0.5));
        v4 F0[3];
        law(kn, muC, cn, ct, zero, n, uRel, sn, st, F0);
        for (int k = 0; k < 3; ++k)
        {
            F[k] = select(change, add(F[k], mul(part, F0[k])), F[k]);
        }
    }

    // The ends: force, torque r (n x F), damping rates cn/m and 3.5 ct/m
    // when in contact now, as rows per lane
    v4 G[3];
    cross(n, F, G);
    const v4 ct35 = mul(dup(3.5), ct);
    v4 endI0[4], endI1[4], endJ0[4], endJ1[4];
    transpose(F[0], F[1], F[2], mul(ri, G[0]), endI0);
    transpose
    (
        mul(ri, G[1]), mul(ri, G[2]),
        select(now, mul(cn, invM[0]), zero),
        select(now, mul(ct35, invM[0]), zero),
        endI1
    );
    transpose(neg(F[0]), neg(F[1]), neg(F[2]), mul(rj, G[0]), endJ0);
    transpose
    (
        mul(rj, G[1]), mul(rj, G[2]),
        select(now, mul(cn, invM[1]), zero),
        select(now, mul(ct35, invM[1]), zero),
        endJ1
    );
    for (int l = 0; l < 4; ++l)
    {
        if ((active >> l) & 1)
        {
            const contactJob& b = job[l];
            if (b.d->toI)
            {
                addEnd(acc[b.i].v, endI0[l], endI1[l]);
            }
            if (b.d->toJ)
            {
                addEnd(acc[b.j].v, endJ0[l], endJ1[l]);
            }
        }
    }
}

#undef DEM_AVX2

#endif

} // End namespace demKernel
} // End namespace Foam

#endif

// ************************************************************************* //
