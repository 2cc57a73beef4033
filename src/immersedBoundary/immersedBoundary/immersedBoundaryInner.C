#include "immersedBoundary.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::findInnerCells()
{
    const cartesianGrid::box& bx = grid_.localBox();
    const label stride[3] = {1, bx.size.x(), bx.size.x()*bx.size.y()};
    const labelVector& nc = grid_.nCells();
    const point& o = grid_.origin();
    const scalar h = h_, h3 = h*h*h;
    const label n = volumeSamples_;
    // A cell whose centre is within half its diagonal of the surface may
    // be cut by it
    const scalar halfDiagonal = 0.5*std::sqrt(3.0)*h;

    innerStart_.setSize(bodies_.size() + 1);
    innerCell_.clear();
    innerVol_.clear();
    innerR_.clear();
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
        // Local box index of a global cell index (periodic wrap); -1 if
        // beyond a wall or outside this box
        auto local = [&](const direction d, label i)
        {
            if (grid_.periodic(d))
            {
                i = ((i % nc[d]) + nc[d]) % nc[d];
            }
            const label li = i - bx.start[d];
            return i >= 0 && i < nc[d] && li >= 0 && li < bx.size[d] ? li : -1;
        };
        for (label k = lo.z(); k <= hi.z(); ++k)
        {
            const label lk = local(2, k);
            for (label j = lo.y(); j <= hi.y() && lk >= 0; ++j)
            {
                const label lj = local(1, j);
                for (label i = lo.x(); i <= hi.x() && lj >= 0; ++i)
                {
                    const label li = local(0, i);
                    if (li < 0)
                    {
                        continue;
                    }
                    const vector r
                    (
                        o.x() + (i + 0.5)*h - b.x.x(),
                        o.y() + (j + 0.5)*h - b.x.y(),
                        o.z() + (k + 0.5)*h - b.x.z()
                    );
                    const scalar dist = mag(r);
                    scalar vol = h3;
                    vector rc = r;
                    if (dist >= R + halfDiagonal)
                    {
                        continue;
                    }
                    if (dist > R - halfDiagonal)
                    {
                        // n^2 rows of n points along x: the points of a
                        // row inside the sphere are those within its
                        // half-chord, counted and summed in closed form
                        label count = 0;
                        vector sum(Zero);
                        for (label c = 0; c < n; ++c)
                        {
                            const scalar rz = r.z() + ((c + 0.5)/n - 0.5)*h;
                            for (label a = 0; a < n; ++a)
                            {
                                const scalar ry =
                                    r.y() + ((a + 0.5)/n - 0.5)*h;
                                const scalar w2 = R2 - ry*ry - rz*rz;
                                if (w2 <= 0)
                                {
                                    continue;
                                }
                                const scalar w = std::sqrt(w2);
                                // Points rx_m = r.x + ((m + 0.5)/n - 0.5) h,
                                // m = 0..n-1, with |rx_m| < w
                                const scalar t = 0.5*n - 0.5 - r.x()/h*n;
                                const label m0 = max
                                (
                                    label(std::floor(t - w/h*n)) + 1,
                                    label(0)
                                );
                                const label m1 = min
                                (
                                    label(std::ceil(t + w/h*n)) - 1,
                                    n - 1
                                );
                                if (m1 < m0)
                                {
                                    continue;
                                }
                                const label m = m1 - m0 + 1;
                                count += m;
                                sum.x() += m*(r.x() + (0.5*(m0 + m1) + 0.5)*h/n - 0.5*h);
                                sum.y() += m*ry;
                                sum.z() += m*rz;
                            }
                        }
                        if (count == 0)
                        {
                            continue;
                        }
                        vol = h3*count/(n*n*n);
                        rc = sum/count;
                    }
                    innerCell_.append
                    (
                        cellOfBox_[li*stride[0] + lj*stride[1] + lk*stride[2]]
                    );
                    innerVol_.append(vol);
                    innerR_.append(rc);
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
