// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    poissonFFT: the layer solves, the tridiagonal systems in y split over
    the processors that hold the same lines in different planes: on the
    layer path (split in y only, walls in y), where each box holds whole x-z
    planes, transformed locally, and on the pencil path split in y too.  The
    partition method: the last plane of each box but the top one is a
    separator, each box eliminates its other planes locally with the two
    separators next to it as unknowns, and the separators' own small
    tridiagonal system (one equation per box boundary and line) is solved
    by one processor per line: its equations go to that processor and the
    solved separators come back (two small exchanges, about 96 bytes per
    line and processor, in place of the slab path's two transposes of the
    whole field).
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"
#include "processorBoxes.H"
#include "UPstream.H"
#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // Per wavenumber, what a box sends: its first interior row's terms of
    // the separator below it (diagonal, upper, right-hand side) and its own
    // separator's (lower, diagonal, right-hand side)
    enum packetSlot { lowB, lowC, lowRe, lowIm, ownA, ownB, ownRe, ownIm, nSlots };
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::poissonFFT::layerSplit() const
{
    if (Pstream::nProcs() == 1 || (grid_.periodic(vector::Y) && Ny_ > 1))
    {
        return false;
    }
    const List<cartesianGrid::box>& boxes = processorBoxes::New(grid_.mesh()).boxes();
    for (const cartesianGrid::box& b : boxes)
    {
        if (b.size.x() != Nx_ || b.size.z() != Nz_ || b.size.y() < 1)
        {
            return false;
        }
    }

    // The plans read and write the cell fields: plain box order only
    const cartesianGrid::box& b = grid_.localBox();
    bool boxOrder = true;
    for (label k = 0; boxOrder && k < Nz_; ++k)
    {
        for (label j = 0; boxOrder && j < b.size.y(); ++j)
        {
            for (label i = 0; boxOrder && i < Nx_; ++i)
            {
                boxOrder =
                    grid_.cellLabel(b.start + labelVector(i, j, k))
                 == i + Nx_*(j + b.size.y()*k);
            }
        }
    }
    reduce(boxOrder, andOp<bool>());
    return boxOrder;
}


void Foam::poissonFFT::setChain(const labelList& members)
{
    // members: the processors of layerComm_, in its rank order
    const List<cartesianGrid::box>& boxes = processorBoxes::New(grid_.mesh()).boxes();
    layerStart_.setSize(members.size());
    layerSize_.setSize(members.size());
    forAll(members, i)
    {
        layerStart_[i] = boxes[members[i]].start.y();
        layerSize_[i] = boxes[members[i]].size.y();
    }
    chain_ = identity(members.size());
    std::sort
    (
        chain_.begin(), chain_.end(),
        [&](label p, label q) { return layerStart_[p] < layerStart_[q]; }
    );
    chainPos_ = chain_.find(members.find(Pstream::myProcNo()));
}


void Foam::poissonFFT::setLayers()
{
    layerComm_ = UPstream::worldComm;
    setChain(identity(Pstream::nProcs()));

    const cartesianGrid::box& b = grid_.localBox();
    J0_ = jStart_ = b.start.y();
    ny_ = b.size.y();
    J1_ = J0_ + ny_;
    C0_ = 0;
    C1_ = Nz_*Nxh_;
    direct_ = true;

    const label n = ny_, C = C1_;
    slab_.setSize(n*Nz_*Nx_);
    spectrum_.setSize(n*C);
    lambda_.setSize(C);
    beta_.setSize(C);
    work_.setSize(n*C);
    gWork_.setSize(n*C);
    hFirst_.setSize(C);
}


void Foam::poissonFFT::eliminateLayers
(
    complex* data,
    const label C,
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular
) const
{
    const label n = ny_, J0 = jStart_;
    const label nChain = chain_.size();
    const bool below = chainPos_ > 0;
    const bool above = chainPos_ < nChain - 1;    // own separator: row n - 1
    const label m = above ? n - 1 : n;              // interior rows

    // The operator scaled by the transforms' size (see solveColumns), the
    // x-z eigenvalues of the C lines in lambda_
    const scalar N = Nx_*Nz_;
    const scalar c = N*coeffs.y();

    // The packet: (singular) this box's part of the mean mode, for the
    // serial solve of that singular line, then nSlots values per line
    const label nMean = singular ? 2*n : 0;
    if (sendBuf_.size() < nMean + nSlots*C) sendBuf_.setSize(nMean + nSlots*C);
    double* pk = sendBuf_.data() + nMean;
    std::fill(pk, pk + nSlots*C, 0.0);
    for (label j = 0; j < n && singular; ++j)
    {
        sendBuf_[2*j] = data[j*C].real();
        sendBuf_[2*j + 1] = data[j*C].imag();
    }

    // Interior x = p + s_below g + s_above h: p (in place of b) and g by
    // the Thomas algorithm; h is the last column of the inverse, a product
    // of the eliminated upper band, formed on the way back
    scalar* g = gWork_.data();
    scalar* beta = beta_.data();
    scalar* h = hFirst_.data();
    if (m > 0)
    {
        const scalar d0 = N*layerDiag[J0];
        for (label l = 0; l < C; ++l)
        {
            beta[l] = 1/(d0 + lambda_[l]);
            data[l] *= beta[l];
            g[l] = below ? -c*beta[l] : 0;
        }
        for (label j = 1; j < m; ++j)
        {
            complex* dj = data + j*C;
            scalar* gj = g + j*C;
            scalar* wj = work_.data() + j*C;
            const scalar d = N*layerDiag[J0 + j];
            for (label l = 0; l < C; ++l)
            {
                wj[l] = c*beta[l];
                const scalar bl = 1/(d + lambda_[l] - c*wj[l]);
                beta[l] = bl;
                dj[l] = (dj[l] - c*dj[l - C])*bl;
                gj[l] = -c*gj[l - C]*bl;
            }
        }
        for (label l = 0; l < C; ++l)
        {
            h[l] = -c*beta[l];
        }
        for (label j = m - 2; j >= 0; --j)
        {
            complex* dj = data + j*C;
            scalar* gj = g + j*C;
            const scalar* wp = work_.data() + (j + 1)*C;
            for (label l = 0; l < C; ++l)
            {
                dj[l] -= wp[l]*dj[l + C];
                gj[l] -= wp[l]*gj[l + C];
                h[l] *= -wp[l];
            }
        }
    }

    // The terms of the separator below (row J0 - 1) and of the own one
    // (row J1 - 1): c x_{J1-2} + d s + c x_{J1} = b
    for (label l = 0; l < C; ++l)
    {
        double* q = pk + nSlots*l;
        if (below)
        {
            if (m > 0)
            {
                const complex p0 = data[l];
                q[lowB] = c*g[l];
                q[lowC] = above ? c*h[l] : 0;
                q[lowRe] = -c*p0.real();
                q[lowIm] = -c*p0.imag();
            }
            else
            {
                q[lowC] = c;        // x_{J0} is the own separator
            }
        }
        if (above)
        {
            complex r = data[(n - 1)*C + l];
            scalar B = N*layerDiag[J0 + n - 1] + lambda_[l];
            scalar A = below ? c : 0;
            if (m > 0)
            {
                const label i = (m - 1)*C + l;
                r -= c*data[i];
                A = c*g[i];
                B += c*(-c*beta[l]);
            }
            q[ownA] = A;
            q[ownB] = B;
            q[ownRe] = r.real();
            q[ownIm] = r.imag();
        }
    }
}


Foam::label Foam::poissonFFT::layerLines
(
    const label C,
    const label member
) const
{
    return share(C, layerSize_.size(), member);
}


Foam::label Foam::poissonFFT::meanSolver(const label C) const
{
    label q = 0;
    while (layerLines(C, q + 1) == 0) ++q;
    return q;
}


void Foam::poissonFFT::exchangeLayers
(
    const label C,
    const bool singular,
    const bool toSolvers
) const
{
    // The separators' system of each line is solved by one member (lines
    // shared out in member order).  toSolvers: each member's equations of
    // a member's lines to it, and the mean mode's parts to member 0 (which
    // owns line 0); else back: the two separators next to each member for
    // the lines solved here, and the mean mode's rows
    const label nMembers = layerSize_.size();
    const label me = chain_[chainPos_], m0 = meanSolver(C);
    auto lines = [&](label q) { return layerLines(C, q + 1) - layerLines(C, q); };
    auto mean = [&](label p) { return singular ? 2*layerSize_[p] : 0; };

    List<int> sendSize(nMembers), sendOffset(nMembers);
    List<int> recvSize(nMembers), recvOffset(nMembers);
    label so = 0, ro = 0;
    for (label q = 0; q < nMembers; ++q)
    {
        const label send = toSolvers
            ? (q == m0 ? mean(me) : 0) + nSlots*lines(q)
            : (me == m0 ? mean(q) : 0) + 4*lines(me);
        const label recv = toSolvers
            ? (me == m0 ? mean(q) : 0) + nSlots*lines(me)
            : (q == m0 ? mean(me) : 0) + 4*lines(q);
        // toSolvers: slices of the packet (the mean mode before the lines
        // of its solver m0, the first member with lines)
        const label at = toSolvers
            ? (q == m0 ? 0 : mean(me)) + nSlots*layerLines(C, q) : so;
        sendOffset[q] = int(sizeof(double)*at);
        sendSize[q] = int(sizeof(double)*send);
        recvOffset[q] = int(sizeof(double)*ro);
        recvSize[q] = int(sizeof(double)*recv);
        so += send;
        ro += recv;
    }
    if (recvBuf_.size() < ro) recvBuf_.setSize(ro);

    if (!toSolvers)
    {
        // Pack: per member, its mean-mode rows (from member 0), then per
        // line solved here the separators below and above it
        if (sendBuf_.size() < so) sendBuf_.setSize(so);
        const label nLocal = lines(me);
        const label nSep = chain_.size() - 1;
        double* to = sendBuf_.data();
        for (label q = 0; q < nMembers; ++q)
        {
            if (me == m0 && singular)
            {
                for (label j = 0; j < layerSize_[q]; ++j, to += 2)
                {
                    const complex v = meanLine_[layerStart_[q] + j];
                    to[0] = v.real();
                    to[1] = v.imag();
                }
            }
            const label pos = chain_.find(q);
            const complex* below = pos > 0 ? &sepValues_[(pos - 1)*nLocal] : nullptr;
            const complex* above = pos < nSep ? &sepValues_[pos*nLocal] : nullptr;
            for (label l = 0; l < nLocal; ++l, to += 4)
            {
                const complex b = below ? below[l] : complex(0);
                const complex a = above ? above[l] : complex(0);
                to[0] = b.real();
                to[1] = b.imag();
                to[2] = a.real();
                to[3] = a.imag();
            }
        }
    }

    UPstream::allToAll
    (
        reinterpret_cast<const char*>(sendBuf_.cdata()), sendSize, sendOffset,
        reinterpret_cast<char*>(recvBuf_.data()), recvSize, recvOffset,
        layerComm_
    );
    layerOffset_.setSize(nMembers);
    forAll(recvOffset, p)
    {
        layerOffset_[p] = recvOffset[p]/sizeof(double);
    }
}


void Foam::poissonFFT::solveSeparators
(
    const label C,
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular
) const
{
    const label nChain = chain_.size();
    const label me = chain_[chainPos_];
    const label nLocal = layerLines(C, me + 1) - layerLines(C, me);
    const bool meanHere = singular && me == meanSolver(C);
    auto packet = [&](label pos)
    {
        const label p = chain_[pos];
        return recvBuf_.cdata() + layerOffset_[p] + (meanHere ? 2*layerSize_[p] : 0);
    };

    // s_q between chain positions q and q + 1 for the lines solved here, by
    // the Thomas algorithm over all of them at once; the singular mean mode
    // (line 0, of the first member with lines) is solved whole below
    const label nSep = nChain - 1;
    const label l0 = meanHere ? 1 : 0;
    sepValues_.setSize(nSep*nLocal);
    sepValues_ = complex(0);
    List<scalar> upper(nSep*nLocal, Zero);
    complex* s = sepValues_.data();
    for (label q = 0; q < nSep; ++q)
    {
        const double* own = packet(q);
        const double* up = packet(q + 1);
        for (label l = l0; l < nLocal; ++l)
        {
            const double* o = own + nSlots*l;
            const double* u = up + nSlots*l;
            const scalar A = o[ownA];
            const scalar B = o[ownB] + u[lowB];
            const complex r(o[ownRe] + u[lowRe], o[ownIm] + u[lowIm]);
            const label i = q*nLocal + l;
            const scalar bl = q == 0 ? 1/B : 1/(B - A*upper[i - nLocal]);
            upper[i] = u[lowC]*bl;
            s[i] = q == 0 ? r*bl : (r - A*s[i - nLocal])*bl;
        }
    }
    for (label q = nSep - 2; q >= 0; --q)
    {
        for (label l = l0; l < nLocal; ++l)
        {
            const label i = q*nLocal + l;
            s[i] -= upper[i]*s[i + nLocal];
        }
    }

    if (meanHere)
    {
        meanLine_.setSize(Ny_);
        for (label pos = 0; pos < nChain; ++pos)
        {
            const label p = chain_[pos];
            const double* v = recvBuf_.cdata() + layerOffset_[p];
            for (label j = 0; j < layerSize_[p]; ++j)
            {
                meanLine_[layerStart_[p] + j] = complex(v[2*j], v[2*j + 1]);
            }
        }
        const scalar N = Nx_*Nz_;
        const scalar lambda0 = lambda_[0];
        solveBlock
        (
            meanLine_.data(), 1, &lambda0, N*coeffs.y(), scalarList(N*layerDiag), true
        );
    }
}


void Foam::poissonFFT::substituteLayers
(
    complex* data,
    const label C,
    const vector& coeffs,
    const bool singular
) const
{
    const label n = ny_;
    const label nChain = chain_.size();
    const bool below = chainPos_ > 0;
    const bool above = chainPos_ < nChain - 1;
    const label m = above ? n - 1 : n;
    const scalar c = Nx_*Nz_*coeffs.y();

    // The separators next to this box, from their solvers, and (singular)
    // the mean mode's rows, from its solver
    List<complex> sBelow(C), sAbove(C);
    const label m0 = meanSolver(C);
    forAll(layerSize_, q)
    {
        const double* v = recvBuf_.cdata() + layerOffset_[q];
        if (q == m0 && singular)
        {
            for (label j = 0; j < n; ++j, v += 2)
            {
                data[j*C] = complex(v[0], v[1]);
            }
        }
        for (label l = layerLines(C, q); l < layerLines(C, q + 1); ++l, v += 4)
        {
            sBelow[l] = complex(v[0], v[1]);
            sAbove[l] = complex(v[2], v[3]);
        }
    }
    if (singular)
    {
        sBelow[0] = sAbove[0] = 0;      // line 0 is set: no correction
    }

    // The interior, from the separators below and above
    if (above)
    {
        for (label l = singular ? 1 : 0; l < C; ++l)
        {
            data[(n - 1)*C + l] = sAbove[l];
        }
    }
    if (m > 0)
    {
        const scalar* g = gWork_.cdata();
        scalar* h = hFirst_.data();
        for (label l = 0; l < C; ++l)
        {
            h[l] = -c*beta_[l];
        }
        for (label j = m - 1; j >= 0; --j)
        {
            complex* dj = data + j*C;
            const scalar* gj = g + j*C;
            const scalar* wj = work_.cdata() + j*C;
            for (label l = 0; l < C; ++l)
            {
                if (below) dj[l] += sBelow[l]*gj[l];
                if (above) dj[l] += sAbove[l]*h[l];
                if (j > 0) h[l] *= -wj[l];
            }
        }
    }
}


// ************************************************************************* //
