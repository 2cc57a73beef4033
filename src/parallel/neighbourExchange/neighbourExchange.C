// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourExchange.H"
#include "UIPstream.H"
#include "UOPstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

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

    //- Post the non-blocking reads of recv[q] and writes of send[q] for the
    //  non-empty ones, and wait for them
    template<class T>
    void swapMessages
    (
        const UList<List<T>>& send,
        List<List<T>>& recv,
        const int tag
    )
    {
        const label start = UPstream::nRequests();
        forAll(recv, q)
        {
            if (recv[q].size())
            {
                UIPstream::read
                (
                    UPstream::commsTypes::nonBlocking, q,
                    reinterpret_cast<char*>(recv[q].data()), recv[q].byteSize(),
                    tag
                );
            }
        }
        forAll(send, q)
        {
            if (send[q].size() && q != Pstream::myProcNo())
            {
                UOPstream::write
                (
                    UPstream::commsTypes::nonBlocking, q,
                    reinterpret_cast<const char*>(send[q].cdata()),
                    send[q].byteSize(), tag
                );
            }
        }
        UPstream::waitRequests(start);
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::neighbourExchange::findNeighbours()
{
    const label me = Pstream::myProcNo();
    const vector L(hi_ - lo_);
    DynamicList<label> nbrs;
    isNeighbour_ = false;
    forAll(boxLo_, q)
    {
        if (q == me)
        {
            continue;
        }
        // Some shift of q's box within reach of mine in every direction
        bool near = true;
        for (direction d = 0; d < 3 && near; ++d)
        {
            bool nearD = false;
            for (label s = -1; s <= 1; ++s)
            {
                if (s && !periodic_[d])
                {
                    continue;
                }
                const scalar qLo = boxLo_[q][d] + s*L[d];
                const scalar qHi = boxHi_[q][d] + s*L[d];
                nearD = nearD
                 || (qLo < boxHi_[me][d] + reach_ && qHi > boxLo_[me][d] - reach_);
            }
            near = nearD;
        }
        if (near)
        {
            nbrs.append(q);
            isNeighbour_[q] = true;
        }
    }
    neighbours_.transfer(nbrs);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourExchange::neighbourExchange
(
    const cartesianGrid& grid,
    const scalar reach
)
:
    procBoxes_(processorBoxes::New(grid.mesh())),
    boxLo_(procBoxes_.size()),
    boxHi_(procBoxes_.size()),
    lo_(grid.origin()),
    hi_(grid.origin() + cmptMultiply(grid.spacing(), vector(grid.nCells()))),
    reach_(reach),
    isNeighbour_(procBoxes_.size(), false),
    tag_(UPstream::msgType() + 7)
{
    forAll(boxLo_, q)
    {
        const cartesianGrid::box& b = procBoxes_[q];
        boxLo_[q] = lo_ + cmptMultiply(grid.spacing(), vector(b.start));
        boxHi_[q] = boxLo_[q] + cmptMultiply(grid.spacing(), vector(b.size));
    }
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = grid.periodic(d);
    }
    findNeighbours();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourExchange::require(const scalar r)
{
    if (r > reach_)
    {
        reach_ = r;
        findNeighbours();
    }
}


Foam::point Foam::neighbourExchange::image
(
    const point& p,
    const labelVector& s
) const
{
    point q(p);
    for (direction d = 0; d < 3; ++d)
    {
        q[d] += s[d]*(hi_[d] - lo_[d]);
    }
    return q;
}


void Foam::neighbourExchange::targets
(
    const point& p,
    const scalar r,
    DynamicList<label>& procs,
    DynamicList<labelVector>& shifts
) const
{
    const label me = Pstream::myProcNo();
    const scalar r2 = sqr(r);
    labelVector from(Zero), to(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        // Image s = +1 lies above hi (shift +L), needed near lo
        from[d] = periodic_[d] && hi_[d] - p[d] < r ? -1 : 0;
        to[d] = periodic_[d] && p[d] - lo_[d] < r ? 1 : 0;
    }
    labelVector s;
    for (s.z() = from.z(); s.z() <= to.z(); ++s.z())
    for (s.y() = from.y(); s.y() <= to.y(); ++s.y())
    for (s.x() = from.x(); s.x() <= to.x(); ++s.x())
    {
        const point q(image(p, s));
        const bool self = s == labelVector::zero;
        auto test = [&](const label proci)
        {
            if (distSqrToBox(q, boxLo_[proci], boxHi_[proci]) < r2)
            {
                procs.append(proci);
                shifts.append(s);
            }
        };
        // This processor in its place among the neighbours
        bool meDone = self;
        for (const label proci : neighbours_)
        {
            if (!meDone && proci > me)
            {
                test(me);
                meDone = true;
            }
            test(proci);
        }
        if (!meDone)
        {
            test(me);
        }
    }
}


void Foam::neighbourExchange::exchange
(
    const UList<List<char>>& send,
    List<List<char>>& recv,
    const bool anyProcessor
) const
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    recv.setSize(nProcs);
    for (List<char>& r : recv)
    {
        r.clear();
    }
    if (!Pstream::parRun())
    {
        return;
    }

    bool local = true;
    forAll(send, q)
    {
        local = local && (q == me || send[q].empty() || isNeighbour_[q]);
    }
    if (anyProcessor)
    {
        reduce(local, andOp<bool>());
    }
    else if (!local)
    {
        FatalErrorInFunction
            << "A message to a processor beyond the reach " << reach_
            << " of processor " << me << exit(FatalError);
    }

    // The sizes: from the neighbours alone, or from all
    List<labelList> sendSize(nProcs), recvSize(nProcs);
    const labelList all(identity(nProcs));
    for (const label q : local ? neighbours_ : all)
    {
        if (q != me)
        {
            sendSize[q] = labelList(1, send[q].size());
            recvSize[q].setSize(1);
        }
    }
    swapMessages(sendSize, recvSize, tag_);
    forAll(recv, q)
    {
        if (recvSize[q].size())
        {
            recv[q].setSize(recvSize[q][0]);
        }
    }
    swapMessages(send, recv, tag_);
}


// ************************************************************************* //
