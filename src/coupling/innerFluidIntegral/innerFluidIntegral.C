// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    innerFluidIntegral: the cells of the spheres with their solid volumes,
    the integrals over them and the sums of the shared spheres
\*---------------------------------------------------------------------------*/

#include "innerFluidIntegral.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::innerFluidIntegral::innerFluidIntegral
(
    const immersedBoundary& ibm,
    const label volumeSamples
)
:
    ibm_(ibm),
    volumeSamples_(volumeSamples),
    h_(ibm.grid().spacing().x())
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::innerFluidIntegral::findCells(const scalar advance)
{
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    const labelList& cellOfBox = ibm_.cellOfBox();
    const cartesianGrid::box& bx = ibm_.grid().localBox();
    const label stride[3] = {1, bx.size.x(), bx.size.x()*bx.size.y()};
    const point& o = ibm_.grid().origin();
    const scalar h = h_, rh = 1/h_;
    const label n = volumeSamples_;
    const scalar hs = h/n;
    // A row's chord of length l (in units of h) in a cell: volume l h hs^2
    const scalar rowVolume = h*hs*hs;

    start_.setSize(bodies.size() + 1);
    cell_.clear();
    vol_.clear();
    r_.clear();

    // Per cell of a grid line along x: the rows' chord lengths in it [h]
    // and their moments about the centre; whole rows as difference lists
    DynamicList<scalar> length;
    DynamicList<vector> moment;
    DynamicList<label> fullRows;
    DynamicList<vector> fullYZ;

    forAll(bodies, bi)
    {
        const immersedBoundary::body& b = bodies[bi];
        start_[bi] = cell_.size();
        if (!b.free)
        {
            continue;
        }
        const point xb(b.x + advance*b.U);
        const scalar R = 0.5*b.d, R2 = R*R;
        labelVector lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = label(std::floor((xb[d] - R - o[d])*rh));
            hi[d] = label(std::floor((xb[d] + R - o[d])*rh));
        }
        const label nx = hi.x() - lo.x() + 1;
        length.setSize(nx);
        moment.setSize(nx);
        fullRows.setSize(nx + 1);
        fullYZ.setSize(nx + 1);
        // The centre in units of h from the origin
        const scalar sx = (xb.x() - o.x())*rh;

        // Rows along x, n x n per cell in y and z: the chord of each is
        // exact, shared out to the line's cells (the cells it covers whole
        // through the difference lists: O(1) per row)
        for (label k = lo.z(); k <= hi.z(); ++k)
        {
            const label lk = ibm_.localIndex(2, k);
            for (label j = lo.y(); j <= hi.y() && lk >= 0; ++j)
            {
                const label lj = ibm_.localIndex(1, j);
                if (lj < 0)
                {
                    continue;
                }
                length = 0;
                moment = Zero;
                fullRows = 0;
                fullYZ = Zero;
                auto partial = [&](const label i, const scalar s0,
                                   const scalar s1, const scalar ry, const scalar rz)
                {
                    const scalar l = s1 - s0;
                    length[i - lo.x()] += l;
                    moment[i - lo.x()] +=
                        l*vector((0.5*(s0 + s1) - sx)*h, ry, rz);
                };
                for (label c = 0; c < n; ++c)
                {
                    const scalar rz = o.z() + (k*n + c + 0.5)*hs - xb.z();
                    for (label a = 0; a < n; ++a)
                    {
                        const scalar ry = o.y() + (j*n + a + 0.5)*hs - xb.y();
                        const scalar w2 = R2 - ry*ry - rz*rz;
                        if (w2 <= 0)
                        {
                            continue;
                        }
                        const scalar w = std::sqrt(w2)*rh;
                        const scalar ta = max(sx - w, scalar(lo.x()));
                        const scalar tb = min(sx + w, scalar(hi.x() + 1));
                        const label ia = min(label(std::floor(ta)), hi.x());
                        const label ib = min(label(std::floor(tb)), hi.x());
                        if (ia == ib)
                        {
                            partial(ia, ta, tb, ry, rz);
                            continue;
                        }
                        partial(ia, ta, ia + 1, ry, rz);
                        partial(ib, ib, tb, ry, rz);
                        if (ia + 1 < ib)
                        {
                            fullRows[ia + 1 - lo.x()] += 1;
                            fullRows[ib - lo.x()] -= 1;
                            fullYZ[ia + 1 - lo.x()] += vector(0, ry, rz);
                            fullYZ[ib - lo.x()] -= vector(0, ry, rz);
                        }
                    }
                }
                label rows = 0;
                vector yz(Zero);
                for (label i = lo.x(); i <= hi.x(); ++i)
                {
                    rows += fullRows[i - lo.x()];
                    yz += fullYZ[i - lo.x()];
                    scalar l = length[i - lo.x()] + rows;
                    const label li = ibm_.localIndex(0, i);
                    if (li < 0 || l <= 0)
                    {
                        continue;
                    }
                    const vector m
                    (
                        moment[i - lo.x()]
                      + vector(rows*(i + 0.5 - sx)*h, yz.y(), yz.z())
                    );
                    cell_.append
                    (
                        cellOfBox[li*stride[0] + lj*stride[1] + lk*stride[2]]
                    );
                    vol_.append(l*rowVolume);
                    r_.append(m/l);
                }
            }
        }
    }
    start_.last() = cell_.size();
}


void Foam::innerFluidIntegral::moments
(
    const vectorField& u,
    List<vector>& P,
    List<vector>& L
) const
{
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    P.setSize(bodies.size());
    L.setSize(bodies.size());
    forAll(bodies, bi)
    {
        vector p(Zero), l(Zero);
        for (label c = start_[bi]; c < start_[bi + 1]; ++c)
        {
            const vector& uc = u[cell_[c]];
            p += vol_[c]*uc;
            l += vol_[c]*(r_[c] ^ uc);
        }
        P[bi] = p;
        L[bi] = l;
    }
}


void Foam::innerFluidIntegral::sumShared(List<vector>& P, List<vector>& L) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    const labelListList& shared = ibm_.shared();

    // The buffers to and from q list the bodies shared with q in the same
    // order on both sides (immersedBoundary::shared): six values each
    List<scalarList> sendBuf(nProcs), recvBuf(nProcs);
    const label start = UPstream::nRequests();
    forAll(shared, q)
    {
        if (shared[q].empty())
        {
            continue;
        }
        recvBuf[q].setSize(6*shared[q].size());
        UIPstream::read
        (
            Pstream::commsTypes::nonBlocking,
            q,
            reinterpret_cast<char*>(recvBuf[q].data()),
            recvBuf[q].byteSize()
        );
        scalarList& buf = sendBuf[q];
        buf.setSize(6*shared[q].size());
        scalar* v = buf.data();
        for (const label bi : shared[q])
        {
            for (direction d = 0; d < 3; ++d)
            {
                *v++ = P[bi][d];
                *v++ = L[bi][d];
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
    UPstream::waitRequests(start);

    // The totals, summed in the order of the processors on all of them
    List<vector> P0(P), L0(L);
    forAll(bodies, bi)
    {
        if (bodies[bi].procs.size() > 1)
        {
            P[bi] = Zero;
            L[bi] = Zero;
        }
    }
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me)
        {
            forAll(bodies, bi)
            {
                if (bodies[bi].procs.size() > 1)
                {
                    P[bi] += P0[bi];
                    L[bi] += L0[bi];
                }
            }
            continue;
        }
        const scalar* v = recvBuf[q].cdata();
        for (const label bi : shared[q])
        {
            for (direction d = 0; d < 3; ++d)
            {
                P[bi][d] += *v++;
                L[bi][d] += *v++;
            }
        }
    }
}


bool Foam::innerFluidIntegral::fromLastStage(const label stage)
{
    // Within a step the last stage's end, over the volume the sphere was
    // predicted to take, is this stage's start: the stages' integrals then
    // add up to the step's.  A body new here had none of that volume in
    // this processor's cells (it lies within the kernels' reach of the
    // last stage): zero, as the sum over the processors needs.  Each step
    // starts afresh, as a restart does
    if (stage == 0)
    {
        return false;
    }
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    P0_.setSize(bodies.size());
    L0_.setSize(bodies.size());
    forAll(bodies, bi)
    {
        const auto iter = end_.cfind(bodies[bi].id);
        P0_[bi] = iter.found() ? iter().first() : Zero;
        L0_[bi] = iter.found() ? iter().second() : Zero;
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::innerFluidIntegral::beginStage
(
    const vectorField& u,
    const label stage
)
{
    if (!fromLastStage(stage))
    {
        findCells(0);
        moments(u, P0_, L0_);
    }
    end_.clear();
}


void Foam::innerFluidIntegral::change
(
    const vectorField& u,
    const scalar dtk,
    List<vector>& P,
    List<vector>& L
)
{
    // d/dt of the integral over the moving volume: at the stage's end
    // over the body advanced by U dt_k.  Over the cells of its start
    // (a fixed volume) the surface's flux u (U.n) is lost: a sphere
    // carried at 4 u_g by a stream then settled 50% too slowly
    const DynamicList<immersedBoundary::body>& bodies = ibm_.bodies();
    findCells(dtk);
    moments(u, P, L);
    forAll(P, bi)
    {
        end_.set(bodies[bi].id, Pair<vector>(P[bi], L[bi]));
        P[bi] -= P0_[bi];
        L[bi] -= L0_[bi];
    }
    sumShared(P, L);
}


// ************************************************************************* //
