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

    //- Distance from p to the box [lo, hi]
    scalar distToBox(const point& p, const point& lo, const point& hi)
    {
        scalar s = 0;
        for (direction d = 0; d < 3; ++d)
        {
            s += sqr(max(scalar(0), max(lo[d] - p[d], p[d] - hi[d])));
        }
        return std::sqrt(s);
    }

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
}


void Foam::demCloud::selectGhosts()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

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
            const point q(image(i, s));
            const bool self = s == labelVector::zero;
            for (label proci = 0; proci < nProcs; ++proci)
            {
                if
                (
                    !(self && proci == me)
                 && distToBox(q, boxLo_[proci], boxHi_[proci]) < cutoff_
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
    // Order: the owned particles, own periodic images, then each other
    // processor's ghosts in processor order.
    nbKey_.setSize(size());
    forAll(id_, i)
    {
        nbKey_[i] = imageKey(id_[i], labelVector::zero);
    }
    nbD_ = d_;
    nbFixed_ = fixed_;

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
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci != me && sendIdx_[proci].size())
        {
            UOPstream os(proci, pBufs);
            os  << keys(proci) << scalarField(d_, sendIdx_[proci])
                << boolList(UIndirectList<bool>(fixed_, sendIdx_[proci]));
        }
    }
    labelList recvSizes(nProcs, Zero);
    if (Pstream::parRun())
    {
        pBufs.finishedSends(recvSizes);
    }

    appendAll(nbKey_, keys(me));
    appendSub<scalar>(nbD_, d_, sendIdx_[me]);
    appendSub(nbFixed_, fixed_, sendIdx_[me]);

    ghostStart_.setSize(nProcs + 1);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        ghostStart_[proci] = nbKey_.size();
        if (proci != me && recvSizes[proci])
        {
            UIPstream is(proci, pBufs);
            appendAll(nbKey_, labelList(is));
            appendAll<scalar>(nbD_, scalarField(is));
            appendAll(nbFixed_, boolList(is));
        }
    }
    ghostStart_[nProcs] = nbKey_.size();

    const label n = nbKey_.size();
    nbX_.setSize(n);
    nbUh_.setSize(n);
    nbUp_.setSize(n);
    nbOmegaP_.setSize(n);
    nbDampN_.setSize(n);
    nbDampT_.setSize(n);
}


void Foam::demCloud::updateGhosts()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label nOwn = size();

    // Own particles, then own periodic images
    SubList<vector>(nbX_, nOwn) = x_;
    SubList<vector>(nbUh_, nOwn) = U_;
    SubList<vector>(nbUp_, nOwn) = Up_;
    SubList<vector>(nbOmegaP_, nOwn) = omegaP_;
    SubList<scalar>(nbDampN_, nOwn) = dampN_;
    SubList<scalar>(nbDampT_, nOwn) = dampT_;

    auto positions = [&](const label proci)
    {
        vectorField q(sendIdx_[proci].size());
        forAll(q, k)
        {
            q[k] = image(sendIdx_[proci][k], sendImage_[proci][k]);
        }
        return q;
    };
    auto place = [&](const label start, const vectorField& x,
        const vectorField& Uh, const vectorField& Up, const vectorField& w,
        const scalarField& dn, const scalarField& dt)
    {
        forAll(x, k)
        {
            nbX_[start + k] = x[k];
            nbUh_[start + k] = Uh[k];
            nbUp_[start + k] = Up[k];
            nbOmegaP_[start + k] = w[k];
            nbDampN_[start + k] = dn[k];
            nbDampT_[start + k] = dt[k];
        }
    };

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const labelList& idx = sendIdx_[proci];
        if (proci != me && idx.size())
        {
            UOPstream os(proci, pBufs);
            os  << positions(proci) << vectorField(U_, idx)
                << vectorField(Up_, idx) << vectorField(omegaP_, idx)
                << scalarField(dampN_, idx) << scalarField(dampT_, idx);
        }
    }
    labelList recvSizes(nProcs, Zero);
    if (Pstream::parRun())
    {
        pBufs.finishedSends(recvSizes);
    }

    const labelList& own = sendIdx_[me];
    place
    (
        nOwn, positions(me), vectorField(U_, own), vectorField(Up_, own),
        vectorField(omegaP_, own), scalarField(dampN_, own),
        scalarField(dampT_, own)
    );
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci != me && recvSizes[proci])
        {
            UIPstream is(proci, pBufs);
            const vectorField x(is), Uh(is), Up(is), w(is);
            const scalarField dn(is), dt(is);
            place(ghostStart_[proci], x, Uh, Up, w, dn, dt);
        }
    }
}


void Foam::demCloud::buildLists()
{
    cells_->bin(nbX_);
    const scalar reach = contact_->range() + skin_;

    nbOffset_.setSize(size() + 1);
    DynamicList<label> partners(12*size());
    DynamicList<label> mine;
    forAll(x_, i)
    {
        nbOffset_[i] = partners.size();
        if (fixed_[i])
        {
            continue;
        }
        const point& xi = x_[i];
        const scalar ri = 0.5*d_[i];
        mine.clear();
        for (const label c : cells_->neighbours(cells_->cellIndex(xi)))
        {
            for (label j = cells_->first(c); j >= 0; j = cells_->next(j))
            {
                if
                (
                    j != i
                 && magSqr(nbX_[j] - xi) < sqr(ri + 0.5*nbD_[j] + reach)
                )
                {
                    mine.append(j);
                }
            }
        }
        // Partners in the order of their ids: the force sums then do not
        // depend on the decomposition or on the storage order
        std::sort
        (
            mine.begin(),
            mine.end(),
            [&](const label a, const label b) { return nbKey_[a] < nbKey_[b]; }
        );
        partners.append(mine);
    }
    nbOffset_[size()] = partners.size();
    nbPartners_.transfer(partners);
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
    selectGhosts();
    updateGhosts();
    buildLists();
    xBuild_ = x_;
}


bool Foam::demCloud::listsValid() const
{
    const scalar limit = sqr(0.5*skin_);
    bool valid = true;
    forAll(x_, i)
    {
        valid = valid && magSqr(x_[i] - xBuild_[i]) < limit;
    }
    return returnReduce(valid, andOp<bool>());
}


// ************************************************************************* //
