#include "immersedBoundary.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::findInnerCells()
{
    const cartesianGrid::box& bx = grid_.localBox();
    const label stride[3] = {1, bx.size.x(), bx.size.x()*bx.size.y()};
    const labelVector& nc = grid_.nCells();
    const point& o = grid_.origin();
    const scalar h = h_;
    const label n = volumeSamples_;
    const scalar hs = h/n;
    const scalar pointVolume = hs*hs*hs;

    innerStart_.setSize(bodies_.size() + 1);
    innerCell_.clear();
    innerVol_.clear();
    innerR_.clear();

    // Local box index of a global cell index (periodic wrap); -1 if beyond
    // a wall or outside this box
    auto local = [&](const direction d, label i)
    {
        if (grid_.periodic(d))
        {
            i = ((i % nc[d]) + nc[d]) % nc[d];
        }
        const label li = i - bx.start[d];
        return i >= 0 && i < nc[d] && li >= 0 && li < bx.size[d] ? li : -1;
    };

    // Per cell of a grid line along x: points inside, and their sum
    // relative to the centre
    DynamicList<label> count;
    DynamicList<vector> sum;
    DynamicList<label> fullRows;
    DynamicList<vector> fullYZ;
    auto floorDiv = [](const label a, const label b)
    {
        return a >= 0 ? a/b : -((-a + b - 1)/b);
    };

    forAll(bodies_, bi)
    {
        const body& b = bodies_[bi];
        innerStart_[bi] = innerCell_.size();
        if (!b.free)
        {
            continue;
        }
        const scalar R = 0.5*b.d, R2 = R*R;
        labelVector lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = label(std::floor((b.x[d] - R - o[d])/h));
            hi[d] = label(std::floor((b.x[d] + R - o[d])/h));
        }
        const label nx = hi.x() - lo.x() + 1;
        count.setSize(nx);
        sum.setSize(nx);
        fullRows.setSize(nx + 1);
        fullYZ.setSize(nx + 1);

        // The sub-sample points (n per cell and direction) inside the
        // sphere: along each row of points in x they are those within the
        // row's half-chord, found in closed form, then shared out to the
        // row's cells
        for (label k = lo.z(); k <= hi.z(); ++k)
        {
            const label lk = local(2, k);
            for (label j = lo.y(); j <= hi.y() && lk >= 0; ++j)
            {
                const label lj = local(1, j);
                if (lj < 0)
                {
                    continue;
                }
                count = 0;
                sum = Zero;
                fullRows = 0;
                fullYZ = Zero;
                for (label c = 0; c < n; ++c)
                {
                    const scalar rz = o.z() + (k*n + c + 0.5)*hs - b.x.z();
                    for (label a = 0; a < n; ++a)
                    {
                        const scalar ry = o.y() + (j*n + a + 0.5)*hs - b.x.y();
                        const scalar w2 = R2 - ry*ry - rz*rz;
                        if (w2 <= 0)
                        {
                            continue;
                        }
                        // Points m (global) at x = o + (m + 0.5) hs with
                        // |x - x_c| < w
                        const scalar w = std::sqrt(w2);
                        const label m0 = max
                        (
                            label(std::floor((b.x.x() - w - o.x())/hs - 0.5)) + 1,
                            lo.x()*n
                        );
                        const label m1 = min
                        (
                            label(std::ceil((b.x.x() + w - o.x())/hs - 0.5)) - 1,
                            hi.x()*n + n - 1
                        );
                        if (m1 < m0)
                        {
                            continue;
                        }
                        // The cells the row covers whole (a difference
                        // list: O(1) per row), and its partial end cells
                        const label c0 = floorDiv(m0, n), c1 = floorDiv(m1, n);
                        const label f0 = m0 == c0*n ? c0 : c0 + 1;
                        const label f1 = m1 == c1*n + n - 1 ? c1 : c1 - 1;
                        if (f0 <= f1)
                        {
                            fullRows[f0 - lo.x()] += 1;
                            fullRows[f1 + 1 - lo.x()] -= 1;
                            fullYZ[f0 - lo.x()] += vector(0, ry, rz);
                            fullYZ[f1 + 1 - lo.x()] -= vector(0, ry, rz);
                        }
                        auto partial = [&](const label i)
                        {
                            const label p0 = max(m0, i*n), p1 = min(m1, i*n + n - 1);
                            const label m = p1 - p0 + 1;
                            count[i - lo.x()] += m;
                            sum[i - lo.x()] += vector
                            (
                                m*(o.x() + (0.5*(p0 + p1) + 0.5)*hs - b.x.x()),
                                m*ry,
                                m*rz
                            );
                        };
                        if (c0 == c1)
                        {
                            if (f0 > f1)
                            {
                                partial(c0);
                            }
                        }
                        else
                        {
                            if (c0 < f0)
                            {
                                partial(c0);
                            }
                            if (c1 > f1)
                            {
                                partial(c1);
                            }
                        }
                    }
                }
                // Whole rows: n points each, about the cell's centre in x
                label rows = 0;
                vector yz(Zero);
                for (label i = lo.x(); i <= hi.x(); ++i)
                {
                    rows += fullRows[i - lo.x()];
                    yz += fullYZ[i - lo.x()];
                    if (rows)
                    {
                        count[i - lo.x()] += n*rows;
                        sum[i - lo.x()] += vector
                        (
                            n*rows*(o.x() + (i + 0.5)*h - b.x.x()),
                            n*yz.y(),
                            n*yz.z()
                        );
                    }
                }
                for (label i = lo.x(); i <= hi.x(); ++i)
                {
                    const label li = local(0, i);
                    const label m = count[i - lo.x()];
                    if (li < 0 || m == 0)
                    {
                        continue;
                    }
                    innerCell_.append
                    (
                        cellOfBox_[li*stride[0] + lj*stride[1] + lk*stride[2]]
                    );
                    innerVol_.append(m*pointVolume);
                    innerR_.append(sum[i - lo.x()]/m);
                }
            }
        }
    }
    innerStart_.last() = innerCell_.size();
}


void Foam::immersedBoundary::innerMoments
(
    const vectorField& u,
    List<vector>& P,
    List<vector>& L
) const
{
    P.setSize(bodies_.size());
    L.setSize(bodies_.size());
    forAll(bodies_, bi)
    {
        vector p(Zero), l(Zero);
        for (label c = innerStart_[bi]; c < innerStart_[bi + 1]; ++c)
        {
            const vector& uc = u[innerCell_[c]];
            p += innerVol_[c]*uc;
            l += innerVol_[c]*(innerR_[c] ^ uc);
        }
        P[bi] = p;
        L[bi] = l;
    }
}


void Foam::immersedBoundary::sumShared(List<vector>& P, List<vector>& L) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // The buffers to and from q list the bodies shared with q in the same
    // order on both sides (setExchange): six values each
    List<scalarList> sendBuf(nProcs), recvBuf(nProcs);
    const label start = UPstream::nRequests();
    forAll(shared_, q)
    {
        if (shared_[q].empty())
        {
            continue;
        }
        recvBuf[q].setSize(6*shared_[q].size());
        UIPstream::read
        (
            Pstream::commsTypes::nonBlocking,
            q,
            reinterpret_cast<char*>(recvBuf[q].data()),
            recvBuf[q].byteSize()
        );
        scalarList& buf = sendBuf[q];
        buf.setSize(6*shared_[q].size());
        scalar* v = buf.data();
        for (const label bi : shared_[q])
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
    forAll(bodies_, bi)
    {
        if (bodies_[bi].procs.size() > 1)
        {
            P[bi] = Zero;
            L[bi] = Zero;
        }
    }
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me)
        {
            forAll(bodies_, bi)
            {
                if (bodies_[bi].procs.size() > 1)
                {
                    P[bi] += P0[bi];
                    L[bi] += L0[bi];
                }
            }
            continue;
        }
        const scalar* v = recvBuf[q].cdata();
        for (const label bi : shared_[q])
        {
            for (direction d = 0; d < 3; ++d)
            {
                P[bi][d] += *v++;
                L[bi][d] += *v++;
            }
        }
    }
}


// ************************************************************************* //
