// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demGhosts: migration, ghost copies (processors and periodic images)
\*---------------------------------------------------------------------------*/

#include "demGhosts.H"
#include "contactModel.H"
#include "neighbourBuffers.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- Number of scalars per ghost refreshed every substep
    const Foam::label nGhostData = 14;
}



// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demGhosts::demGhosts(const cartesianGrid& grid)
:
    grid_(grid),
    exchange_(grid, 0),
    requests_(-1)
{}



// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelVector Foam::demGhosts::cellIjk(const point& p) const
{
    labelVector ijk;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (p[d] - grid_.origin()[d])/grid_.spacing()[d];
        ijk[d] = label(std::floor(max(scalar(0), min(s, grid_.nCells()[d] - 0.5))));
    }
    return ijk;
}



Foam::label Foam::demGhosts::ownerOf(const point& p) const
{
    const labelVector ijk(cellIjk(p));
    const List<cartesianGrid::box>& boxes = exchange_.procBoxes().boxes();
    forAll(boxes, proci)
    {
        bool inside = true;
        for (direction d = 0; d < 3; ++d)
        {
            const label i = ijk[d] - boxes[proci].start[d];
            inside = inside && i >= 0 && i < boxes[proci].size[d];
        }
        if (inside)
        {
            return proci;
        }
    }
    return Pstream::myProcNo();
}



void Foam::demGhosts::migrate(demParticles& p, const contactModel& law)
{
    if (!Pstream::parRun())
    {
        kept_ = identity(p.size());
        return;
    }
    const label me = Pstream::myProcNo();

    List<DynamicList<label>> send(Pstream::nProcs());
    DynamicList<label>& keep = kept_;
    keep.clear();
    forAll(p.x(), i)
    {
        const label proci = ownerOf(p.x()[i]);
        (proci == me ? keep : send[proci]).append(i);
    }


    // Any processor: particles read from anywhere at the first rebuild;
    // later they have moved less than half the skin, to neighbours
    neighbourBuffers buffers(exchange_, true);
    forAll(send, proci)
    {
        if (proci != me && send[proci].size())
        {
            p.pack(buffers.out(proci), send[proci]);
        }
    }
    buffers.finishedSends();

    // The particles leaving stay until the sort drops them
    const label nOld = p.size();

    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != me && buffers.received(proci))
        {
            p.unpack(buffers.in(proci));
        }
    }
    for (label i = nOld; i < p.size(); ++i)
    {
        keep.append(i);
    }
    p.setDerived(law, nOld);
}



void Foam::demGhosts::select(const demParticles& p, const scalar cutoff)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    List<DynamicList<label>> sendI(nProcs);
    List<DynamicList<labelVector>> sendS(nProcs);
    DynamicList<label> procs;
    DynamicList<labelVector> shifts;
    forAll(p.x(), i)
    {
        procs.clear();
        shifts.clear();
        exchange_.targets(p.x()[i], cutoff, procs, shifts);
        forAll(procs, k)
        {
            sendI[procs[k]].append(i);
            sendS[procs[k]].append(shifts[k]);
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
    // A ghost's key: its particle's, with the image (sent as two halves)
    auto key = [&](const label proci, const label k)
    {
        const labelVector& s = sendImage_[proci][k];
        const label code = (s.x() + 1) + 3*(s.y() + 1) + 9*(s.z() + 1);
        return p.key()[sendIdx_[proci][k]] - 13 + code;
    };
    auto keyHalves = [&](const label proci, const bool high)
    {
        labelList h(sendIdx_[proci].size());
        forAll(h, k)
        {
            const sortKey v = key(proci, k);
            h[k] = label(high ? v >> 32 : v & 0xffffffffu);
        }
        return h;
    };

    neighbourBuffers buffers(exchange_);
    for (const label proci : exchange_.neighbours())
    {
        if (sendIdx_[proci].size())
        {
            buffers.out(proci)
                << keyHalves(proci, true) << keyHalves(proci, false)
                << scalarField(p.d(), sendIdx_[proci])
                << boolList(UIndirectList<bool>(p.fixed(), sendIdx_[proci]));
        }
    }
    buffers.finishedSends();

    key_.clear();
    fixed_.clear();
    DynamicField<scalar>& gD = radius_;
    gD.clear();
    start_.setSize(nProcs + 1);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        start_[proci] = key_.size();
        if (proci == me)
        {
            forAll(sendIdx_[me], k)
            {
                const label i = sendIdx_[me][k];
                key_.append(key(me, k));
                gD.append(p.d()[i]);
                fixed_.append(p.fixed()[i]);
            }
        }
        else if (buffers.received(proci))
        {
            Istream& is = buffers.in(proci);
            const labelList high(is), low(is);
            forAll(high, k)
            {
                key_.append
                (
                    (sortKey(std::uint32_t(high[k])) << 32)
                  | sortKey(std::uint32_t(low[k]))
                );
            }
            gD.append(scalarField(is));
            fixed_.append(boolList(is));
        }
    }
    start_[nProcs] = key_.size();

    // gD becomes the radii
    const label n = key_.size();
    const scalar pi6 = constant::mathematical::pi/6;
    mass_.setSize(n);
    forAll(gD, g)
    {
        // As mass(i) of the owner
        mass_[g] = p.rhoP()*pi6*pow3(gD[g]);
        radius_[g] = 0.5*gD[g];
    }
    x_.setSize(n);
    Uh_.setSize(n);
    cs_.setSize(n);
}



void Foam::demGhosts::send(const demParticles& p)
{
    // This processor's own periodic images
    const label me = Pstream::myProcNo();
    {
        const labelList& idx = sendIdx_[me];
        const List<labelVector>& img = sendImage_[me];
        const label start = start_[me];
        forAll(idx, k)
        {
            const label i = idx[k];
            const label g = start + k;
            x_[g] = exchange_.image(p.x()[i], img[k]);
            Uh_[g] = p.U()[i];
            cs_[g] = p.cs()[i];
        }
    }
    requests_ = -1;
    if (!Pstream::parRun())
    {
        return;
    }


    // Other processors': one message each way, of a size both sides know
    // since the rebuild (no exchange of sizes)
    const label nProcs = Pstream::nProcs();
    recvBuf_.setSize(nProcs);
    sendBuf_.setSize(nProcs);
    requests_ = UPstream::nRequests();
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const label n = start_[proci + 1] - start_[proci];
        if (proci != me && n)
        {
            scalarList& buf = recvBuf_[proci];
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
        scalarList& buf = sendBuf_[proci];
        buf.setSize(nGhostData*idx.size());
        scalar* b = buf.data();
        forAll(idx, k)
        {
            const label i = idx[k];
            const point q(exchange_.image(p.x()[i], img[k]));
            const contactState& cs = p.cs()[i];
            const vector* v[4] = {&q, &p.U()[i], &cs.Up, &cs.omegaP};
            for (const vector* c : v)
            {
                *b++ = c->x();
                *b++ = c->y();
                *b++ = c->z();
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
}



void Foam::demGhosts::receive()
{
    if (requests_ < 0)
    {
        return;
    }
    UPstream::waitRequests(requests_);
    requests_ = -1;

    const label me = Pstream::myProcNo();
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        const label g0 = start_[proci];
        const label g1 = start_[proci + 1];
        if (proci == me || g1 == g0)
        {
            continue;
        }
        const scalar* b = recvBuf_[proci].cdata();
        for (label g = g0; g < g1; ++g)
        {
            contactState& cs = cs_[g];
            vector* v[4] = {&x_[g], &Uh_[g], &cs.Up, &cs.omegaP};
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



void Foam::demGhosts::update(const demParticles& p)
{
    send(p);
    receive();
}



void Foam::demGhosts::keepUsed(labelUList& ghostPair)
{
    // The ghosts in some ghost pair (about half of those within reach of
    // the box), in their order, with their state of this substep
    const label nGhosts = x_.size();
    labelList newIndex(nGhosts, -1);
    for (const label g : ghostPair)
    {
        newIndex[g] = 0;
    }
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    labelListList usedK(nProcs);
    labelList nSent(start_.size(), Zero);
    label n = 0;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const label g0 = start_[proci];
        const label g1 = start_[proci + 1];
        nSent[proci] = g1 - g0;
        start_[proci] = n;
        DynamicList<label> k;
        for (label g = g0; g < g1; ++g)
        {
            if (newIndex[g] == 0)
            {
                k.append(g - g0);
                key_[n] = key_[g];
                radius_[n] = radius_[g];
                mass_[n] = mass_[g];
                fixed_[n] = fixed_[g];
                x_[n] = x_[g];
                Uh_[n] = Uh_[g];
                cs_[n] = cs_[g];
                newIndex[g] = n++;
            }
        }
        usedK[proci].transfer(k);
    }
    start_[nProcs] = n;
    key_.setSize(n);
    radius_.setSize(n);
    mass_.setSize(n);
    fixed_.setSize(n);
    x_.setSize(n);
    Uh_.setSize(n);
    cs_.setSize(n);
    for (label& g : ghostPair)
    {
        g = newIndex[g];
    }


    // Each sender keeps what its receiver uses
    auto keep = [&](const label proci, const labelList& k)
    {
        sendIdx_[proci] = labelList(UIndirectList<label>(sendIdx_[proci], k));
        sendImage_[proci] =
            List<labelVector>(UIndirectList<labelVector>(sendImage_[proci], k));
    };
    keep(me, usedK[me]);
    neighbourBuffers buffers(exchange_);
    for (const label proci : exchange_.neighbours())
    {
        // To every processor that sent ghosts (its block may be empty
        // now, but it waits for the answer)
        if (nSent[proci])
        {
            buffers.out(proci) << usedK[proci];
        }
    }
    buffers.finishedSends();
    for (const label proci : exchange_.neighbours())
    {
        if (sendIdx_[proci].size())
        {
            keep(proci, labelList(buffers.in(proci)));
        }
    }
}


// ************************************************************************* //
