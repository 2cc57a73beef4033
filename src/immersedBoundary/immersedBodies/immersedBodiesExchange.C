// SPDX-License-Identifier: GPL-3.0-or-later
#include "immersedBodies.H"
#include "neighbourBuffers.H"
#include "clockTime.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBodies::distribute(demCloud& cloud)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label nOwned = bodies_.size();
    for (label bi = 0; bi < nOwned; ++bi)
    {
        setProcs(bodies_[bi]);
    }

    if (Pstream::parRun())
    {
        // The cells a kernel touches lie within its reach plus half a cell
        // of the centre in each direction: the processors holding them
        // are neighbours of the exchange then
        scalar reach = 0;
        for (const body& b : bodies_)
        {
            reach = max(reach, supportReach(b) + h_);
        }
        reduce(reach, maxOp<scalar>());
        cloud.requireReach(reach);

        // Each sphere to the other processors its kernels reach: the data
        // both sides need to place its markers identically
        const label nData = 12;
        List<DynamicList<scalar>> out(nProcs);
        for (label bi = 0; bi < nOwned; ++bi)
        {
            const body& b = bodies_[bi];
            for (const label q : b.procs)
            {
                if (q == me)
                {
                    continue;
                }
                DynamicList<scalar>& o = out[q];
                o.append(b.id);
                o.append(b.d);
                o.append(b.free);
                for (const vector* v : {&b.x, &b.U, &b.omega})
                {
                    o.append(v->x());
                    o.append(v->y());
                    o.append(v->z());
                }
            }
        }

        neighbourBuffers buffers(cloud.exchange());
        forAll(out, q)
        {
            if (out[q].size())
            {
                buffers.out(q) << scalarList(out[q]);
            }
        }
        buffers.finishedSends();
        for (const label q : cloud.exchange().neighbours())
        {
            if (!buffers.received(q))
            {
                continue;
            }
            const scalarList data(buffers.in(q));
            for (label k = 0; k + nData <= data.size(); k += nData)
            {
                const scalar* v = &data[k];
                body b;
                b.id = label(v[0]);
                b.owner = q;
                b.local = -1;
                b.d = v[1];
                b.free = v[2] != 0;
                b.x = vector(v[3], v[4], v[5]);
                b.U = vector(v[6], v[7], v[8]);
                b.omega = vector(v[9], v[10], v[11]);
                b.shape = shapeOf(b.d);
                b.start = 0;
                b.key = 0;
                b.nMarkers = shapes_[b.shape].size();
                setProcs(b);
                bodies_.append(b);
            }
        }
    }

    // One order on every processor: the spheres shared with other
    // processors first (their partial sums travel while the others are
    // interpolated), each group in the order of the cells holding their
    // centres (neighbours in memory reuse each other's cells in cache),
    // then by id
    const vector& h = grid_.spacing();
    const point& x0 = grid_.origin();
    const labelVector& n = grid_.nCells();
    auto cellKey = [&](const point& x)
    {
        int64_t key = 0;
        for (direction d = 3; d-- > 0; )
        {
            const label i = min(max(label(std::floor((x[d] - x0[d])/h[d])), 0), n[d] - 1);
            key = key*n[d] + i;
        }
        return key;
    };
    for (body& b : bodies_)
    {
        b.key = cellKey(b.x);
    }
    std::sort
    (
        bodies_.begin(),
        bodies_.end(),
        [](const body& a, const body& b)
        {
            const bool sa = a.procs.size() > 1, sb = b.procs.size() > 1;
            if (sa != sb)
            {
                return sa;
            }
            return a.key != b.key ? a.key < b.key : a.id < b.id;
        }
    );
}


void Foam::immersedBodies::setExchange()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    List<DynamicList<label>> shared(nProcs);
    labelList size(nProcs, Zero);
    forAll(bodies_, bi)
    {
        body& b = bodies_[bi];
        if (b.procs.size() < 2)
        {
            continue;
        }
        forAll(b.procs, j)
        {
            const label q = b.procs[j];
            if (q != me)
            {
                // The layout of the buffers to and from q is the same:
                // the shared bodies in id order, three values per marker
                shared[q].append(bi);
                b.offset[j] = size[q];
                size[q] += 3*b.nMarkers;
            }
        }
    }
    shared_.setSize(nProcs);
    sendBuf_.setSize(nProcs);
    recvBuf_.setSize(nProcs);
    forAll(shared, q)
    {
        shared_[q].transfer(shared[q]);
        sendBuf_[q].setSize(size[q]);
        recvBuf_[q].setSize(size[q]);
    }
}


void Foam::immersedBodies::sendPartialSums(const vectorField& Ui)
{
    requests_ = -1;
    if (!Pstream::parRun())
    {
        return;
    }
    requests_ = UPstream::nRequests();
    forAll(recvBuf_, q)
    {
        scalarList& buf = recvBuf_[q];
        if (buf.size())
        {
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking,
                q,
                reinterpret_cast<char*>(buf.data()),
                buf.byteSize()
            );
        }
    }
    forAll(sendBuf_, q)
    {
        scalarList& buf = sendBuf_[q];
        if (buf.empty())
        {
            continue;
        }
        scalar* p = buf.data();
        for (const label bi : shared_[q])
        {
            const body& b = bodies_[bi];
            for (label l = b.start; l < b.start + b.nMarkers; ++l)
            {
                *p++ = Ui[l].x();
                *p++ = Ui[l].y();
                *p++ = Ui[l].z();
            }
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking,
            q,
            reinterpret_cast<const char*>(buf.cdata()),
            buf.byteSize()
        );
    }
}


void Foam::immersedBodies::completePartialSums(vectorField& Ui)
{
    if (requests_ < 0)
    {
        return;
    }
    clockTime clock;
    UPstream::waitRequests(requests_);
    waitTime_ += clock.elapsedTime();
    requests_ = -1;
    const label me = Pstream::myProcNo();

    // The partial sums in the order of the processors: the same total on
    // every processor sharing the sphere
    for (const body& b : bodies_)
    {
        if (b.procs.size() < 2)
        {
            continue;
        }
        for (label m = 0; m < b.nMarkers; ++m)
        {
            const label l = b.start + m;
            vector sum(Zero);
            forAll(b.procs, j)
            {
                const label q = b.procs[j];
                if (q == me)
                {
                    sum += Ui[l];
                }
                else
                {
                    const scalar* v = &recvBuf_[q][b.offset[j] + 3*m];
                    sum += vector(v[0], v[1], v[2]);
                }
            }
            Ui[l] = sum;
        }
    }
}


// ************************************************************************* //
