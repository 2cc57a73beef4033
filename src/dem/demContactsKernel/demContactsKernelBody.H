// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Description
    demContacts: the contact kernel of demContactsKernel.H, written once for
    every instruction set.  Included (no guard) in the body of a class
    derived from a lanes class of demLanes.H (its V, M, Row, L and
    operations), typedef Ln of that lanes class, under its target pragma.

Usage
    \verbatim
    #pragma GCC target("avx2")
    struct avx2 : public demLanes::avx2
    {
        typedef demLanes::avx2 Ln;
        #include "demContactsKernelBody.H"
    };
    \endverbatim

\*---------------------------------------------------------------------------*/

//- dampingScale: h > 0.9 ? 0.9/h : 1
static inline V dampingScale(const V h)
{
    const V limit = dup(0.9);
    const M over = gt(h, limit);
    const V one = dup(1);
    if (!bits(over))
    {
        return one;
    }
    return select(over, div(limit, select(over, h, one)), one);
}

//- The contacts of L pairs added to the sums (demContacts::evaluate's
//  contact and add), the force by the law's laneForce
template<class Law>
__attribute__((flatten)) static void contactKernel
(
    const Law& law,
    const contactJob job[L],
    const vector* x,
    const vector* U,
    const contactState* cs,
    contactEnd* acc,
    const double dtS,
    const double rangeS
)
{
    const V dt = dup(dtS);
    const V range = dup(rangeS);

    // The ends' states, the pair's data
    V xi[3], Ui[3], xj[3], Uj[3];
    V ci0[4], ci1[4], cj0[4], cj1[4], d[4], invM[2];
    {
        const double* pxi[L];
        const double* pUi[L];
        const double* pxj[L];
        const double* pUj[L];
        const double* pci0[L];
        const double* pci1[L];
        const double* pcj0[L];
        const double* pcj1[L];
        const double* pd[L];
        const double* pm[L];
        for (int l = 0; l < L; ++l)
        {
            const contactJob& b = job[l];
            pxi[l] = x[b.i].cdata();
            pUi[l] = U[b.i].cdata();
            pxj[l] = b.xj->cdata();
            pUj[l] = b.Uj->cdata();
            pci0[l] = cs[b.i].Up.cdata();
            pci1[l] = pci0[l] + 4;
            pcj0[l] = b.cj->Up.cdata();
            pcj1[l] = pcj0[l] + 4;
            pd[l] = &b.d->cn;
            pm[l] = &b.d->invMi;
        }
        rows<3>(pxi, xi);
        rows<3>(pUi, Ui);
        rows<3>(pxj, xj);
        rows<3>(pUj, Uj);
        rows<4>(pci0, ci0);
        rows<4>(pci1, ci1);
        rows<4>(pcj0, cj0);
        rows<4>(pcj1, cj1);
        rows<4>(pd, d);
        rows<2>(pm, invM);
    }
    const V cn = d[0];
    const V ct = d[1];
    const V ri = d[2];
    const V rj = d[3];

    // Separation now and at the substep's start, gaps
    V r[3], rOld[3];
    for (int k = 0; k < 3; ++k)
    {
        r[k] = sub(xj[k], xi[k]);
        rOld[k] = sub(r[k], mul(dt, sub(Uj[k], Ui[k])));
    }
    const V dist = vsqrt(dot(r, r));
    const V rs = add(ri, rj);
    const V gap = sub(dist, rs);
    const M now = lt(gap, range);

    // oldGap
    const V rOld2 = dot(rOld, rOld);
    const V reach = add(rs, range);
    const M beforeSq = lt(rOld2, mul(reach, reach));
    V gapOld = select(beforeSq, neg(range), mul(dup(2), range));
    const M crossing = mxor(beforeSq, now);
    if (bits(crossing))
    {
        const V g = sub(vsqrt(rOld2), rs);
        const V exact =
            select
            (
                beforeSq,
                vmin(g, mul(range, dup(1 - 1e-15))),
                vmax(g, range)
            );
        gapOld = select(crossing, exact, gapOld);
    }
    const M before = lt(gapOld, range);
    const int active = bits(mor(now, before));
    if (!active)
    {
        return;
    }

    // Normal, relative velocity at the contact point, damping limiters
    const V inv = div(dup(1), dist);
    V n[3], w[3], wxn[3], uRel[3];
    for (int k = 0; k < 3; ++k)
    {
        n[k] = mul(inv, r[k]);
    }
    // c*0: Up x, y, z, omegaP x; c*1: omegaP y, z, dampN, dampT
    const V wi[3] = {ci0[3], ci1[0], ci1[1]};
    const V wj[3] = {cj0[3], cj1[0], cj1[1]};
    for (int k = 0; k < 3; ++k)
    {
        w[k] = add(mul(ri, wi[k]), mul(rj, wj[k]));
    }
    cross(w, n, wxn);
    for (int k = 0; k < 3; ++k)
    {
        uRel[k] = add(sub(ci0[k], cj0[k]), wxn[k]);
    }
    const V sn = dampingScale(mul(dt, add(ci1[2], cj1[2])));
    const V st = dampingScale(mul(dt, add(ci1[3], cj1[3])));

    // contactModel::substepForce
    V F[3];
    law.template laneForce<Ln>(cn, ct, sub(range, gap), n, uRel, sn, st, F);
    for (int k = 0; k < 3; ++k)
    {
        F[k] = select(now, F[k], zero());
    }
    const M change = mxor(now, before);
    if (bits(change))
    {
        const V one = dup(1);
        const V num = select(now, sub(range, gap), sub(range, gapOld));
        const V den = select(now, sub(gapOld, gap), sub(gap, gapOld));
        const V part = sub(div(num, select(change, den, one)), dup(0.5));
        V F0[3];
        law.template laneForce<Ln>(cn, ct, zero(), n, uRel, sn, st, F0);
        for (int k = 0; k < 3; ++k)
        {
            F[k] = select(change, add(F[k], mul(part, F0[k])), F[k]);
        }
    }

    // The ends: force, torque r (n x F), damping rates cn/m and 3.5 ct/m
    // when in contact now, as a row per lane
    V G[3];
    cross(n, F, G);
    const V ct35 = mul(dup(3.5), ct);
    Row endI[L], endJ[L];
    {
        const V colI[8] =
        {
            F[0], F[1], F[2], mul(ri, G[0]), mul(ri, G[1]), mul(ri, G[2]),
            select(now, mul(cn, invM[0]), zero()),
            select(now, mul(ct35, invM[0]), zero())
        };
        toRows(colI, endI);
    }
    {
        const V colJ[8] =
        {
            neg(F[0]), neg(F[1]), neg(F[2]),
            mul(rj, G[0]), mul(rj, G[1]), mul(rj, G[2]),
            select(now, mul(cn, invM[1]), zero()),
            select(now, mul(ct35, invM[1]), zero())
        };
        toRows(colJ, endJ);
    }
    for (int l = 0; l < L; ++l)
    {
        if ((active >> l) & 1)
        {
            const contactJob& b = job[l];
            if (b.d->toI)
            {
                addRow(acc[b.i].v, endI[l]);
            }
            if (b.d->toJ)
            {
                addRow(acc[b.j].v, endJ[l]);
            }
        }
    }
}


// ************************************************************************* //
