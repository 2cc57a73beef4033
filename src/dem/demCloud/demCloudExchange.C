/*---------------------------------------------------------------------------*\
    demCloud: periodic wrap, migration, ghost copies (processors and
    periodic images) and the neighbour lists
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "PstreamBuffers.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Append the sublist of l at idx
    template<class T>
    void appendSub(List<T>& out, const UList<T>& l, const labelUList& idx)
    {
        const label n0 = out.size();
        out.setSize(n0 + idx.size());
        forAll(idx, k)
        {
            out[n0 + k] = l[idx[k]];
        }
    }

    //- Append all of l
    template<class T>
    void appendAll(List<T>& out, const UList<T>& l)
    {
        appendSub(out, l, identity(l.size()));
    }

    //- Squared distance from p to the box [lo, hi]
    scalar distSqrToBox(const point& p, const point& lo, const point& hi)
    {
        scalar s = 0;
        for (direction d = 0; d < 3; ++d)
        {
            s += sqr(max(scalar(0), max(lo[d] - p[d], p[d] - hi[d])));
        }
        return s;
    }

    //- Number of scalars per ghost refreshed every substep
    const Foam::label nGhostData = 14;

    //- Sort key of a partner: its id and periodic image (-1, 0, 1 per axis)
    label imageKey(const label id, const labelVector& s)
    {
        return 27*id + (s.x() + 1) + 3*(s.y() + 1) + 9*(s.z() + 1);
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::point Foam::demCloud::image(const label i, const labelVector& s) const
{
    point q(x_[i]);
    for (direction d = 0; d < 3; ++d)
    {
        q[d] += s[d]*(hi_[d] - lo_[d]);
    }
    return q;
}


void Foam::demCloud::migrate()
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label me = Pstream::myProcNo();

    List<DynamicList<label>> send(Pstream::nProcs());
    DynamicList<label> keep(size());
    forAll(x_, i)
    {
        const label proci = ownerOf(x_[i]);
        (proci == me ? keep : send[proci]).append(i);
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(send, proci)
    {
        if (proci != me && send[proci].size())
        {
            const labelList& s = send[proci];
            scalarList c(8*s.size());
            forAll(s, k)
            {
                const contactState& cs = cs_[s[k]];
                const scalar v[8] =
                {
                    cs.Up.x(), cs.Up.y(), cs.Up.z(), cs.omegaP.x(),
                    cs.omegaP.y(), cs.omegaP.z(), cs.dampN, cs.dampT
                };
                for (label m = 0; m < 8; ++m)
                {
                    c[8*k + m] = v[m];
                }
            }
            UOPstream os(proci, pBufs);
            os  << labelList(UIndirectList<label>(id_, s))
                << boolList(UIndirectList<bool>(fixed_, s))
                << scalarField(d_, s) << c
                << vectorField(x_, s) << vectorField(U_, s)
                << vectorField(omega_, s) << vectorField(fExt_, s)
                << vectorField(tExt_, s) << vectorField(fc_, s)
                << vectorField(tc_, s);
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);

    if (keep.size() != size())
    {
        subset(keep);
    }

    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != me && recvSizes[proci])
        {
            UIPstream is(proci, pBufs);
            appendAll(id_, labelList(is));
            appendAll(fixed_, boolList(is));
            appendAll<scalar>(d_, scalarField(is));
            const scalarList c(is);
            List<contactState> cs(c.size()/8);
            forAll(cs, k)
            {
                const scalar* v = &c[8*k];
                cs[k] = contactState
                {
                    vector(v[0], v[1], v[2]), vector(v[3], v[4], v[5]),
                    v[6], v[7]
                };
            }
            appendAll(cs_, cs);
            vectorField* v[7] = {&x_, &U_, &omega_, &fExt_, &tExt_, &fc_, &tc_};
            for (vectorField* f : v)
            {
                appendAll<vector>(*f, vectorField(is));
            }
        }
    }
    setDerived();
}


void Foam::demCloud::sortSpatially()
{
    // By linked cell (all owned centres lie in this processor's box now),
    // then by id: the order depends on the state only.  (The cells in
    // lexicographic order: the partners of a particle then come in a few
    // streams through memory, which the hardware prefetches; a Z-order
    // was slower.)
    cells_->sort(x_, UList<point>());
    labelList& order = order_;
    order.setSize(size());
    label n = 0;
    for (label c = 0; c < cells_->nCells(); ++c)
    {
        const label b = n;
        for (label k = cells_->cellBegin(c); k < cells_->cellEnd(c); ++k)
        {
            // Insertion sort by id: a cell holds a few particles
            const label i = cells_->sorted(k);
            label m = n++;
            while (m > b && id_[order[m - 1]] > id_[i])
            {
                order[m] = order[m - 1];
                --m;
            }
            order[m] = i;
        }
    }

    bool same = true;
    forAll(order, k)
    {
        same = same && order[k] == k;
    }
    if (!same)
    {
        subset(order);
    }
}


void Foam::demCloud::selectGhosts()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const scalar cutoff2 = sqr(cutoff_);

    List<DynamicList<label>> sendI(nProcs);
    List<DynamicList<labelVector>> sendS(nProcs);
    forAll(x_, i)
    {
        const point& p = x_[i];
        labelVector from(Zero), to(Zero);
        for (direction d = 0; d < 3; ++d)
        {
            // Image s = +1 lies above hi (shift +L), needed near lo
            from[d] = periodic_[d] && hi_[d] - p[d] < cutoff_ ? -1 : 0;
            to[d] = periodic_[d] && p[d] - lo_[d] < cutoff_ ? 1 : 0;
        }
        labelVector s;
        for (s.z() = from.z(); s.z() <= to.z(); ++s.z())
        for (s.y() = from.y(); s.y() <= to.y(); ++s.y())
        for (s.x() = from.x(); s.x() <= to.x(); ++s.x())
        {
            const bool self = s == labelVector::zero;
            if (self && nProcs == 1)
            {
                continue;
            }
            const point q(image(i, s));
            for (label proci = 0; proci < nProcs; ++proci)
            {
                if
                (
                    !(self && proci == me)
                 && distSqrToBox(q, boxLo_[proci], boxHi_[proci]) < cutoff2
                )
                {
                    sendI[proci].append(i);
                    sendS[proci].append(s);
                }
            }
        }
    }
    sendIdx_.setSize(nProcs);
    sendImage_.setSize(nProcs);
    forAll(sendI, proci)
    {
        sendIdx_[proci].transfer(sendI[proci]);
        sendImage_[proci].transfer(sendS[proci]);
    }

    // What stays fixed until the next rebuild: keys, diameters, flags.
    // Ghosts in processor order, this processor's own periodic images at
    // its place.
    auto keys = [&](const label proci)
    {
        labelList k(sendIdx_[proci].size());
        forAll(k, n)
        {
            k[n] = imageKey(id_[sendIdx_[proci][n]], sendImage_[proci][n]);
        }
        return k;
    };

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    labelList recvSizes(nProcs, Zero);
    if (Pstream::parRun())
    {
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci != me && sendIdx_[proci].size())
            {
                UOPstream os(proci, pBufs);
                os  << keys(proci) << scalarField(d_, sendIdx_[proci])
                    << boolList(UIndirectList<bool>(fixed_, sendIdx_[proci]));
            }
        }
        pBufs.finishedSends(recvSizes);
    }

    gKey_.clear();
    gFixed_.clear();
    DynamicField<scalar>& gD = gRadius_;
    gD.clear();
    ghostStart_.setSize(nProcs + 1);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        ghostStart_[proci] = gKey_.size();
        if (proci == me)
        {
            gKey_.append(keys(me));
            for (const label i : sendIdx_[me])
            {
                gD.append(d_[i]);
                gFixed_.append(fixed_[i]);
            }
        }
        else if (recvSizes[proci])
        {
            UIPstream is(proci, pBufs);
            gKey_.append(labelList(is));
            gD.append(scalarField(is));
            gFixed_.append(boolList(is));
        }
    }
    ghostStart_[nProcs] = gKey_.size();

    // gD becomes the radii
    const label n = gKey_.size();
    const scalar pi6 = constant::mathematical::pi/6;
    gMass_.setSize(n);
    forAll(gD, g)
    {
        // As mass(i) of the owner
        gMass_[g] = rhoP_*pi6*pow3(gD[g]);
        gRadius_[g] = 0.5*gD[g];
    }
    gX_.setSize(n);
    gUh_.setSize(n);
    gCs_.setSize(n);
}


void Foam::demCloud::updateGhosts()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // This processor's own periodic images
    {
        const labelList& idx = sendIdx_[me];
        const List<labelVector>& img = sendImage_[me];
        const label start = ghostStart_[me];
        forAll(idx, k)
        {
            const label i = idx[k];
            const label g = start + k;
            gX_[g] = image(i, img[k]);
            gUh_[g] = U_[i];
            gCs_[g] = cs_[i];
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }

    // Other processors': one message each way, of a size both sides know
    // since the rebuild (no exchange of sizes)
    ghostRecv_.setSize(nProcs);
    ghostSend_.setSize(nProcs);
    const label start = UPstream::nRequests();
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const label n = ghostStart_[proci + 1] - ghostStart_[proci];
        if (proci != me && n)
        {
            scalarList& buf = ghostRecv_[proci];
            buf.setSize(nGhostData*n);
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking,
                proci,
                reinterpret_cast<char*>(buf.data()),
                buf.byteSize()
            );
        }
    }
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const labelList& idx = sendIdx_[proci];
        if (proci == me || idx.empty())
        {
            continue;
        }
        const List<labelVector>& img = sendImage_[proci];
        scalarList& buf = ghostSend_[proci];
        buf.setSize(nGhostData*idx.size());
        scalar* b = buf.data();
        forAll(idx, k)
        {
            const label i = idx[k];
            const point q(image(i, img[k]));
            const contactState& cs = cs_[i];
            const vector* v[4] = {&q, &U_[i], &cs.Up, &cs.omegaP};
            for (const vector* p : v)
            {
                *b++ = p->x();
                *b++ = p->y();
                *b++ = p->z();
            }
            *b++ = cs.dampN;
            *b++ = cs.dampT;
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking,
            proci,
            reinterpret_cast<const char*>(buf.cdata()),
            buf.byteSize()
        );
    }
    UPstream::waitRequests(start);

    for (label proci = 0; proci < nProcs; ++proci)
    {
        const label g0 = ghostStart_[proci];
        const label g1 = ghostStart_[proci + 1];
        if (proci == me || g1 == g0)
        {
            continue;
        }
        const scalar* b = ghostRecv_[proci].cdata();
        for (label g = g0; g < g1; ++g)
        {
            contactState& cs = gCs_[g];
            vector* v[4] = {&gX_[g], &gUh_[g], &cs.Up, &cs.omegaP};
            for (vector* p : v)
            {
                p->x() = *b++;
                p->y() = *b++;
                p->z() = *b++;
            }
            cs.dampN = *b++;
            cs.dampT = *b++;
        }
    }
}


void Foam::demCloud::buildLists()
{
    const label nOwn = size();
    cells_->sort(x_, gX_);
    const scalar reach = contact_->range() + skin_;

    // Pairs within reach: owned pairs once (j > i), ghosts from the owned
    // mobile side
    DynamicList<label>& pairJ = pairJ_;
    DynamicList<label>& ghostG = ghostPairG_;
    pairJ.clear();
    ghostG.clear();
    pairStart_.setSize(nOwn + 1);
    ghostPairStart_.setSize(nOwn + 1);
    forAll(x_, i)
    {
        pairStart_[i] = pairJ.size();
        ghostPairStart_[i] = ghostG.size();
        const point& xi = x_[i];
        const scalar ri = radius_[i];
        const bool fi = fixed_[i];
        // Owned partners in the cells after i's own and after i in its
        // own (the others find i), ghosts in every neighbour cell
        const label ci = cells_->cellOfPoint(i);
        for (const label c : cells_->neighbours(ci))
        {
            const label k0 =
                c < ci ? cells_->cellSecondBegin(c) : cells_->cellBegin(c);
            for (label k = k0; k < cells_->cellEnd(c); ++k)
            {
                const label q = cells_->sorted(k);
                if (q < nOwn)
                {
                    if
                    (
                        (c != ci || q > i)
                     && !(fi && fixed_[q])
                     && magSqr(x_[q] - xi) < sqr(ri + radius_[q] + reach)
                    )
                    {
                        pairJ.append(q);
                    }
                }
                else if
                (
                    !fi
                 && magSqr(gX_[q - nOwn] - xi)
                  < sqr(ri + gRadius_[q - nOwn] + reach)
                )
                {
                    ghostG.append(q - nOwn);
                }
            }
        }
    }
    pairStart_[nOwn] = pairJ.size();
    ghostPairStart_[nOwn] = ghostG.size();

    // Flat lists with each pair's squared reach of contact, the exact test
    // (|r| - (r_i + r_j) < Delta_c) widened by a margin of round-off
    const scalar range = contact_->range();
    const scalar margin = 1 + 1e-10;
    pairI_.setSize(pairJ.size());
    pairLim2_.setSize(pairJ.size());
    ghostPairI_.setSize(ghostG.size());
    ghostPairLim2_.setSize(ghostG.size());
    forAll(x_, i)
    {
        for (label p = pairStart_[i]; p < pairStart_[i + 1]; ++p)
        {
            pairI_[p] = i;
            pairLim2_[p] = sqr(radius_[i] + radius_[pairJ[p]] + range)*margin;
        }
        for (label p = ghostPairStart_[i]; p < ghostPairStart_[i + 1]; ++p)
        {
            ghostPairI_[p] = i;
            ghostPairLim2_[p] =
                sqr(radius_[i] + gRadius_[ghostG[p]] + range)*margin;
        }
    }
    candidates_.setCapacity(max(pairJ.size(), ghostG.size()));

    // Effective masses: the moving particle's against a fixed partner
    pairData_.setSize(pairJ.size());
    ghostPairData_.setSize(ghostG.size());

    // The dashpots of the last effective mass (few distinct values)
    scalar mLast = -1, cnLast = 0, ctLast = 0;
    auto damping = [&](pairData& d)
    {
        if (d.mEff != mLast)
        {
            mLast = d.mEff;
            contact_->damping(mLast, cnLast, ctLast);
        }
        d.cn = cnLast;
        d.ct = ctLast;
    };
    forAll(pairJ_, p)
    {
        const label i = pairI_[p];
        const label j = pairJ_[p];
        const scalar mi = mass_[i];
        const scalar mj = mass_[j];
        pairData& d = pairData_[p];
        d.slotI = -1;
        d.slotJ = -1;
        d.mEff = fixed_[i] ? mj : fixed_[j] ? mi : mi*mj/(mi + mj);
        damping(d);
        d.ri = radius_[i];
        d.rj = radius_[j];
        d.invMi = invMass_[i];
        d.invMj = invMass_[j];
        d.share = 1;
    }
    forAll(ghostPairG_, p)
    {
        const label i = ghostPairI_[p];
        const label g = ghostPairG_[p];
        const scalar mi = mass_[i];
        const scalar mg = gMass_[g];
        pairData& d = ghostPairData_[p];
        d.slotI = -1;
        d.slotJ = -1;
        d.mEff = gFixed_[g] ? mi : mi*mg/(mi + mg);
        damping(d);
        d.ri = radius_[i];
        d.rj = gRadius_[g];
        d.invMi = invMass_[i];
        d.invMj = 0;
        // Shared with the ghost's owner unless the ghost is fixed
        d.share = gFixed_[g] ? 1 : 0.5;
    }

    // Rows of the mobile particles: count, then fill with (key, ref);
    // ref 2p (end i of pair p), 2p + 1 (end j), -1 - k (ghost pair k)
    rowStart_.setSize(nOwn + 1);
    rowStart_ = 0;
    forAll(x_, i)
    {
        for (label p = pairStart_[i]; p < pairStart_[i + 1]; ++p)
        {
            rowStart_[i + 1] += !fixed_[i];
            rowStart_[pairJ_[p] + 1] += !fixed_[pairJ_[p]];
        }
        rowStart_[i + 1] += ghostPairStart_[i + 1] - ghostPairStart_[i];
    }
    for (label i = 0; i < nOwn; ++i)
    {
        rowStart_[i + 1] += rowStart_[i];
    }
    const label nSlots = rowStart_[nOwn];
    DynamicList<label>& rowKey = rowKey_;
    DynamicList<label>& rowRef = rowRef_;
    rowKey.setSize(nSlots);
    rowRef.setSize(nSlots);
    labelList& fill = rowFill_;
    fill = SubList<label>(rowStart_, nOwn);
    forAll(x_, i)
    {
        for (label p = pairStart_[i]; p < pairStart_[i + 1]; ++p)
        {
            const label j = pairJ_[p];
            if (!fixed_[i])
            {
                const label e = fill[i]++;
                rowKey[e] = key_[j];
                rowRef[e] = 2*p;
            }
            if (!fixed_[j])
            {
                const label e = fill[j]++;
                rowKey[e] = key_[i];
                rowRef[e] = 2*p + 1;
            }
        }
        for (label k = ghostPairStart_[i]; k < ghostPairStart_[i + 1]; ++k)
        {
            const label e = fill[i]++;
            rowKey[e] = gKey_[ghostPairG_[k]];
            rowRef[e] = -1 - k;
        }
    }

    // Partners in the order of their keys: the force sums then do not
    // depend on the decomposition or on the storage order
    forAll(x_, i)
    {
        const label b = rowStart_[i];
        const label e = rowStart_[i + 1];
        for (label s = b + 1; s < e; ++s)
        {
            const label key = rowKey[s];
            const label ref = rowRef[s];
            label m = s;
            while (m > b && rowKey[m - 1] > key)
            {
                rowKey[m] = rowKey[m - 1];
                rowRef[m] = rowRef[m - 1];
                --m;
            }
            rowKey[m] = key;
            rowRef[m] = ref;
        }
        for (label s = b; s < e; ++s)
        {
            const label ref = rowRef[s];
            if (ref < 0)
            {
                ghostPairData_[-1 - ref].slotI = s;
            }
            else if (ref % 2)
            {
                pairData_[ref/2].slotJ = s;
            }
            else
            {
                pairData_[ref/2].slotI = s;
            }
        }
    }

    // No contacts yet: every slot on end 0, which is zero; room for an end
    // per slot
    slotEnd_.setSize(nSlots);
    slotEnd_ = 0;
    usedSlots_.setSize(nSlots);
    nUsed_ = 0;
    ends_.setSize(nSlots + 1);
    for (scalar& v : ends_[0].v)
    {
        v = 0;
    }
    nEnd_ = 1;
}


void Foam::demCloud::rebuild()
{
    // Wrap into the domain (only here, so that images stay consistent)
    forAll(x_, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                const scalar L = hi_[d] - lo_[d];
                if (x_[i][d] >= hi_[d])
                {
                    x_[i][d] -= L;
                }
                else if (x_[i][d] < lo_[d])
                {
                    x_[i][d] += L;
                }
            }
        }
    }
    migrate();
    sortSpatially();
    selectGhosts();
    updateGhosts();
    buildLists();
    xBuild_ = x_;
    moveBound_ = 0;
    findWallCandidates(dt_);
    ++nRebuilds_;
}


bool Foam::demCloud::listsValid()
{
    // Valid while no particle has moved half the skin.  The bound (dt
    // times the largest speed, summed over the substeps) spares computing
    // the displacements until it comes near; it exceeds the displacements
    // by far more than their round-off, so the answer is always that of
    // the displacements.
    const scalar limit = 0.5*skin_;
    bool valid = moveBound_ < 0.999*limit;
    if (!valid)
    {
        scalar maxMove2 = 0;
        forAll(x_, i)
        {
            maxMove2 = max(maxMove2, magSqr(x_[i] - xBuild_[i]));
        }
        valid = maxMove2 < sqr(limit);
        if (valid)
        {
            moveBound_ = std::sqrt(maxMove2);
        }
    }
    return returnReduce(valid, andOp<bool>());
}


// ************************************************************************* //
