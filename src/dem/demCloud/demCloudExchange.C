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
            UOPstream os(proci, pBufs);
            os  << labelList(UIndirectList<label>(id_, s))
                << boolList(UIndirectList<bool>(fixed_, s))
                << scalarField(d_, s) << scalarField(dampN_, s)
                << scalarField(dampT_, s)
                << vectorField(x_, s) << vectorField(U_, s)
                << vectorField(omega_, s) << vectorField(fExt_, s)
                << vectorField(tExt_, s) << vectorField(fc_, s)
                << vectorField(tc_, s) << vectorField(Up_, s)
                << vectorField(omegaP_, s);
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
            scalarField* s[3] = {&d_, &dampN_, &dampT_};
            for (scalarField* f : s)
            {
                appendAll<scalar>(*f, scalarField(is));
            }
            vectorField* v[9] =
                {&x_, &U_, &omega_, &fExt_, &tExt_, &fc_, &tc_, &Up_, &omegaP_};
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
    // then by id: the order depends on the state only
    cells_->sort(x_, UList<point>());
    labelList& order = order_;
    order.setSize(size());
    for (label c = 0; c < cells_->nCells(); ++c)
    {
        const label b = cells_->cellBegin(c);
        const label e = cells_->cellEnd(c);
        for (label k = b; k < e; ++k)
        {
            // Insertion sort by id: a cell holds a few particles
            const label i = cells_->sorted(k);
            label m = k;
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
    gUp_.setSize(n);
    gOmegaP_.setSize(n);
    gDampN_.setSize(n);
    gDampT_.setSize(n);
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
            gUp_[g] = Up_[i];
            gOmegaP_[g] = omegaP_[i];
            gDampN_[g] = dampN_[i];
            gDampT_[g] = dampT_[i];
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }

    // Other processors': one buffer each way
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    scalarList buf;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const labelList& idx = sendIdx_[proci];
        if (proci == me || idx.empty())
        {
            continue;
        }
        const List<labelVector>& img = sendImage_[proci];
        buf.setSize(nGhostData*idx.size());
        scalar* b = buf.begin();
        forAll(idx, k)
        {
            const label i = idx[k];
            const point q(image(i, img[k]));
            const vector* v[4] = {&q, &U_[i], &Up_[i], &omegaP_[i]};
            for (const vector* p : v)
            {
                *b++ = p->x();
                *b++ = p->y();
                *b++ = p->z();
            }
            *b++ = dampN_[i];
            *b++ = dampT_[i];
        }
        UOPstream os(proci, pBufs);
        os  << buf;
    }
    labelList recvSizes(nProcs, Zero);
    pBufs.finishedSends(recvSizes);

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me || !recvSizes[proci])
        {
            continue;
        }
        UIPstream is(proci, pBufs);
        is  >> buf;
        const label start = ghostStart_[proci];
        const label n = ghostStart_[proci + 1] - start;
        if (buf.size() != nGhostData*n)
        {
            FatalErrorInFunction
                << "Processor " << proci << " sent " << buf.size()
                << " ghost values for " << n << " ghosts"
                << abort(FatalError);
        }
        const scalar* b = buf.cdata();
        for (label g = start; g < start + n; ++g)
        {
            vector* v[4] = {&gX_[g], &gUh_[g], &gUp_[g], &gOmegaP_[g]};
            for (vector* p : v)
            {
                p->x() = *b++;
                p->y() = *b++;
                p->z() = *b++;
            }
            gDampN_[g] = *b++;
            gDampT_[g] = *b++;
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
        for (const label c : cells_->neighbours(cells_->cellOfPoint(i)))
        {
            for (label k = cells_->cellBegin(c); k < cells_->cellEnd(c); ++k)
            {
                const label q = cells_->sorted(k);
                if (q < nOwn)
                {
                    if
                    (
                        q > i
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
    pairMEff_.setSize(pairJ.size());
    ghostPairMEff_.setSize(ghostG.size());
    forAll(pairJ_, p)
    {
        const label i = pairI_[p];
        const label j = pairJ_[p];
        const scalar mi = mass_[i];
        const scalar mj = mass_[j];
        pairMEff_[p] = fixed_[i] ? mj : fixed_[j] ? mi : mi*mj/(mi + mj);
    }
    forAll(ghostPairG_, p)
    {
        const scalar mi = mass_[ghostPairI_[p]];
        const scalar mg = gMass_[ghostPairG_[p]];
        ghostPairMEff_[p] = gFixed_[ghostPairG_[p]] ? mi : mi*mg/(mi + mg);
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
    pairSlotI_.setSize(pairJ_.size());
    pairSlotJ_.setSize(pairJ_.size());
    pairSlotI_ = -1;
    pairSlotJ_ = -1;
    ghostPairSlot_.setSize(ghostPairG_.size());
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
                ghostPairSlot_[-1 - ref] = s;
            }
            else if (ref % 2)
            {
                pairSlotJ_[ref/2] = s;
            }
            else
            {
                pairSlotI_[ref/2] = s;
            }
        }
    }

    // No contacts yet: every slot on end 0, which is zero; room for an end
    // per slot
    slotEnd_.setSize(nSlots);
    slotEnd_ = 0;
    usedSlots_.clear();
    usedSlots_.setCapacity(max(usedSlots_.capacity(), nSlots));
    endF_.setSize(nSlots + 1);
    endT_.setSize(nSlots + 1);
    endRateN_.setSize(nSlots + 1);
    endRateT_.setSize(nSlots + 1);
    endF_[0] = Zero;
    endT_[0] = Zero;
    endRateN_[0] = 0;
    endRateT_[0] = 0;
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
    maxMove2_ = 0;
    findWallCandidates(dt_);
    ++nRebuilds_;
}


bool Foam::demCloud::listsValid() const
{
    return returnReduce(maxMove2_ < sqr(0.5*skin_), andOp<bool>());
}


// ************************************************************************* //
