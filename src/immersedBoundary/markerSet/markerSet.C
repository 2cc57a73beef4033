// SPDX-License-Identifier: GPL-3.0-or-later
#include "markerSet.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::markerSet::kernelAt(const point& X, markerKernel& k) const
{
    const cartesianGrid::box& bx = grid_.localBox();
    const label stride[3] = {1, bx.size.x(), bx.size.x()*bx.size.y()};
    const label n = kernel_->width();
    for (direction d = 0; d < 3; ++d)
    {
        label i0;
        kernel_->weights((X[d] - grid_.origin()[d])/h_ - 0.5, i0, k.w[d]);
        for (label a = 0; a < deltaKernel::maxWidth; ++a)
        {
            // Cells beyond a wall or outside this box take no part here
            const label li = a < n ? localIndex(d, i0 + a) : -1;
            const bool inside = li >= 0;
            k.idx[d][a] = inside ? li*stride[d] : 0;
            if (!inside)
            {
                k.w[d][a] = 0;
            }
        }
    }
}


template<int N, bool Direct>
void Foam::markerSet::interpolate
(
    const vectorField& u,
    const label begin,
    const label end
)
{
    const label* cells = cellOfBox_.cdata();
    const scalar* uc = reinterpret_cast<const scalar*>(u.cdata());
    const label ahead = 8;
    for (label l = begin; l < end; ++l)
    {
        // A shared sphere's marker with no cell here: its partial sum is 0
        if (!local_[l])
        {
            Ui_[l] = Zero;
            continue;
        }
        if (Direct && l + ahead < end)
        {
            // The kernel rows of a marker further on: fetched while this
            // one is summed (rows of N cells are too short for the
            // hardware prefetcher)
            const markerKernel& p = kernel3_[l + ahead];
            for (label c = 0; c < N; ++c)
            {
                for (label b = 0; b < N; ++b)
                {
                    const scalar* r = uc + 3*(p.idx[2][c] + p.idx[1][b] + p.idx[0][0]);
                    __builtin_prefetch(r);
                    __builtin_prefetch(r + 3*N - 1);
                }
            }
        }
        const markerKernel& k = kernel3_[l];
        // Local copies (the compiler cannot tell that the field does not
        // alias them), and one sum per plane: short dependency chains
        scalar wx[N], wy[N], wz[N];
        label ix[N], iy[N], iz[N];
        for (label a = 0; a < N; ++a)
        {
            wx[a] = k.w[0][a]; wy[a] = k.w[1][a]; wz[a] = k.w[2][a];
            ix[a] = k.idx[0][a]; iy[a] = k.idx[1][a]; iz[a] = k.idx[2][a];
        }
        scalar s[N][3];
        for (label c = 0; c < N; ++c)
        {
            s[c][0] = s[c][1] = s[c][2] = 0;
            for (label b = 0; b < N; ++b)
            {
                const label o = iz[c] + iy[b];
                scalar t[3] = {0, 0, 0};
                for (label a = 0; a < N; ++a)
                {
                    const label n = o + ix[a];
                    const scalar* v = uc + 3*(Direct ? n : cells[n]);
                    t[0] += wx[a]*v[0];
                    t[1] += wx[a]*v[1];
                    t[2] += wx[a]*v[2];
                }
                s[c][0] += wy[b]*t[0];
                s[c][1] += wy[b]*t[1];
                s[c][2] += wy[b]*t[2];
            }
        }
        vector sum(Zero);
        for (label c = 0; c < N; ++c)
        {
            sum += wz[c]*vector(s[c][0], s[c][1], s[c][2]);
        }
        Ui_[l] = sum;
    }
}


template<int N, bool Direct>
void Foam::markerSet::spread(const vectorField& dF, vectorField& f) const
{
    const label* cells = cellOfBox_.cdata();
    scalar* fc = reinterpret_cast<scalar*>(f.data());
    const label ahead = 8;
    forAll(kernel3_, l)
    {
        if (!local_[l])
        {
            continue;
        }
        if (Direct && l + ahead < kernel3_.size())
        {
            const markerKernel& p = kernel3_[l + ahead];
            for (label c = 0; c < N; ++c)
            {
                for (label b = 0; b < N; ++b)
                {
                    scalar* r = fc + 3*(p.idx[2][c] + p.idx[1][b] + p.idx[0][0]);
                    __builtin_prefetch(r, 1);
                    __builtin_prefetch(r + 3*N - 1, 1);
                }
            }
        }
        const markerKernel& k = kernel3_[l];
        scalar wx[N], wy[N], wz[N];
        label ix[N], iy[N], iz[N];
        for (label a = 0; a < N; ++a)
        {
            wx[a] = k.w[0][a]; wy[a] = k.w[1][a]; wz[a] = k.w[2][a];
            ix[a] = k.idx[0][a]; iy[a] = k.idx[1][a]; iz[a] = k.idx[2][a];
        }
        const vector g = (dV_[l]*rCellVolume_)*dF[l];
        for (label c = 0; c < N; ++c)
        {
            for (label b = 0; b < N; ++b)
            {
                const label o = iz[c] + iy[b];
                const scalar wyz = wz[c]*wy[b];
                const scalar gx = wyz*g.x(), gy = wyz*g.y(), gz = wyz*g.z();
                for (label a = 0; a < N; ++a)
                {
                    const label n = o + ix[a];
                    scalar* v = fc + 3*(Direct ? n : cells[n]);
                    v[0] += wx[a]*gx;
                    v[1] += wx[a]*gy;
                    v[2] += wx[a]*gz;
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::markerSet::markerSet(const fvMesh& mesh)
:
    grid_(cartesianGrid::New(mesh)),
    kernel_(nullptr),
    h_(grid_.spacing().x()),
    rCellVolume_(1/cmptProduct(grid_.spacing())),
    direct_(true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::markerSet::setKernel(const deltaKernel& kernel)
{
    kernel_ = &kernel;
    const cartesianGrid::box& bx = grid_.localBox();
    cellOfBox_.setSize(cmptProduct(bx.size));
    forAll(cellOfBox_, n)
    {
        const label nx = bx.size.x(), nxy = nx*bx.size.y();
        const labelVector ijk
        (
            bx.start.x() + n % nx,
            bx.start.y() + (n % nxy)/nx,
            bx.start.z() + n/nxy
        );
        cellOfBox_[n] = grid_.cellLabel(ijk);
        direct_ = direct_ && cellOfBox_[n] == n;
    }
}


void Foam::markerSet::place(const immersedBodies& bodies, const scalar tau)
{
    const label n =
        bodies.empty() ? 0 : bodies.last().start + bodies.last().nMarkers;
    X_.setSize(n);
    Ud_.setSize(n);
    dV_.setSize(n);
    Ui_.setSize(n);
    kernel3_.setSize(n);
    local_.setSize(n);

    for (const immersedBodies::body& b : bodies)
    {
        const sphereMarkers& m = bodies.shape(b.shape);
        const point xc = b.x + tau*b.U;
        forAll(m.unit(), j)
        {
            const label l = b.start + j;
            const vector r = m.radius()*m.unit()[j];
            X_[l] = xc + r;
            Ud_[l] = b.U + (b.omega ^ r);
            dV_[l] = m.dV();
            kernelAt(X_[l], kernel3_[l]);
            const markerKernel& k = kernel3_[l];
            bool local = true;
            for (direction d = 0; d < 3; ++d)
            {
                bool any = false;
                for (label a = 0; a < deltaKernel::maxWidth; ++a)
                {
                    any = any || k.w[d][a] != 0;
                }
                local = local && any;
            }
            local_[l] = local;
        }
    }
}


void Foam::markerSet::interpolate
(
    const vectorField& u,
    immersedBodies& bodies
)
{
    // The kernel's width and the cell order (the box's, or mapped) known
    // at compile time: the loops unroll
    const bool three = kernel_->width() == 3;
    auto range = [&](const label begin, const label end)
    {
        if (direct_)
        {
            three
              ? interpolate<3, true>(u, begin, end)
              : interpolate<4, true>(u, begin, end);
        }
        else
        {
            three
              ? interpolate<3, false>(u, begin, end)
              : interpolate<4, false>(u, begin, end);
        }
    };
    // The shared spheres' markers first: their partial sums travel while
    // the rest are interpolated
    range(0, bodies.nSharedMarkers());
    bodies.sendPartialSums(Ui_);
    range(bodies.nSharedMarkers(), X_.size());
    bodies.completePartialSums(Ui_);
}


void Foam::markerSet::spread
(
    const vectorField& dF,
    vectorField& f
) const
{
    const bool three = kernel_->width() == 3;
    if (direct_)
    {
        three ? spread<3, true>(dF, f) : spread<4, true>(dF, f);
    }
    else
    {
        three ? spread<3, false>(dF, f) : spread<4, false>(dF, f);
    }
}


// ************************************************************************* //
