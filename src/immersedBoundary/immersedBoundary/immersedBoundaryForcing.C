#include "immersedBoundary.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::kernelAt(const point& X, markerKernel& k) const
{
    const cartesianGrid::box& bx = grid_.localBox();
    const label stride[3] = {1, bx.size.x(), bx.size.x()*bx.size.y()};
    const label n = kernel_->width();
    for (direction d = 0; d < 3; ++d)
    {
        label i0;
        kernel_->weights((X[d] - grid_.origin()[d])/h_ - 0.5, i0, k.w[d]);
        const label nd = grid_.nCells()[d];
        for (label a = 0; a < deltaKernel::maxWidth; ++a)
        {
            label i = i0 + a;
            if (grid_.periodic(d))
            {
                i = ((i % nd) + nd) % nd;
            }
            const label li = i - bx.start[d];
            // Cells beyond a wall or outside this box take no part here
            const bool inside =
                a < n && i >= 0 && i < nd && li >= 0 && li < bx.size[d];
            k.idx[d][a] = inside ? li*stride[d] : 0;
            if (!inside)
            {
                k.w[d][a] = 0;
            }
        }
    }
}


void Foam::immersedBoundary::placeMarkers(const scalar tau)
{
    label n = 0;
    for (body& b : bodies_)
    {
        b.start = n;
        n += b.nMarkers;
    }
    X_.setSize(n);
    Ud_.setSize(n);
    dV_.setSize(n);
    F_.setSize(n);
    Ui_.setSize(n);
    kernel3_.setSize(n);

    for (const body& b : bodies_)
    {
        const sphereMarkers& m = shapes_[b.shape];
        const point xc = b.x + tau*b.U;
        forAll(m.unit(), j)
        {
            const label l = b.start + j;
            const vector r = m.radius()*m.unit()[j];
            X_[l] = xc + r;
            Ud_[l] = b.U + (b.omega ^ r);
            dV_[l] = m.dV();
            kernelAt(X_[l], kernel3_[l]);
        }
    }
}


template<int N>
void Foam::immersedBoundary::interpolate(const vectorField& u)
{
    const label* cells = cellOfBox_.cdata();
    const vector* uc = u.cdata();
    forAll(kernel3_, l)
    {
        const markerKernel& k = kernel3_[l];
        scalar sx = 0, sy = 0, sz = 0;
        for (label c = 0; c < N; ++c)
        {
            for (label b = 0; b < N; ++b)
            {
                const label o = k.idx[2][c] + k.idx[1][b];
                const scalar wyz = k.w[2][c]*k.w[1][b];
                for (label a = 0; a < N; ++a)
                {
                    const scalar w = wyz*k.w[0][a];
                    const vector& v = uc[cells[o + k.idx[0][a]]];
                    sx += w*v.x();
                    sy += w*v.y();
                    sz += w*v.z();
                }
            }
        }
        Ui_[l] = vector(sx, sy, sz);
    }
}


template<int N>
void Foam::immersedBoundary::spread
(
    const vectorField& dF,
    vectorField& f,
    vectorField& u,
    const scalar dt
) const
{
    const label* cells = cellOfBox_.cdata();
    vector* fc = f.data();
    vector* uc = u.data();
    forAll(kernel3_, l)
    {
        const markerKernel& k = kernel3_[l];
        const vector g = (dV_[l]*rCellVolume_)*dF[l];
        for (label c = 0; c < N; ++c)
        {
            for (label b = 0; b < N; ++b)
            {
                const label o = k.idx[2][c] + k.idx[1][b];
                const scalar wyz = k.w[2][c]*k.w[1][b];
                for (label a = 0; a < N; ++a)
                {
                    const vector df = (wyz*k.w[0][a])*g;
                    const label celli = cells[o + k.idx[0][a]];
                    fc[celli] += df;
                    uc[celli] += dt*df;
                }
            }
        }
    }
}


void Foam::immersedBoundary::interpolateAll(const vectorField& u)
{
    if (kernel_->width() == 3)
    {
        interpolate<3>(u);
    }
    else
    {
        interpolate<4>(u);
    }
    exchange();
}


void Foam::immersedBoundary::spreadAll
(
    const vectorField& dF,
    vectorField& f,
    vectorField& u,
    const scalar dt
) const
{
    if (kernel_->width() == 3)
    {
        spread<3>(dF, f, u, dt);
    }
    else
    {
        spread<4>(dF, f, u, dt);
    }
}


void Foam::immersedBoundary::residual()
{
    scalar maxErr = 0, sum2 = 0;
    label n = 0;
    for (const body& b : bodies_)
    {
        if (b.local < 0)
        {
            continue;
        }
        for (label l = b.start; l < b.start + b.nMarkers; ++l)
        {
            const scalar e = mag(Ud_[l] - Ui_[l]);
            maxErr = max(maxErr, e);
            sum2 += e*e;
        }
        n += b.nMarkers;
    }
    reduce(maxErr, maxOp<scalar>());
    reduce(sum2, sumOp<scalar>());
    reduce(n, sumOp<label>());
    residualMax_ = maxErr;
    residualRms_ = n ? std::sqrt(sum2/n) : 0;
    nMarkersOwned_ = n;
}


// ************************************************************************* //
