/*---------------------------------------------------------------------------*\
    poissonFFT: FFT in x and z, tridiagonal in y, on a cartesianGrid
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"
#include "PstreamBuffers.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(poissonFFT, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::poissonFFT::share
(
    const label n,
    const label nProcs,
    const label proci
)
{
    return (n*proci)/nProcs;
}


namespace
{
    // Call f(i, j, k) over box b cut to the planes [jlo, jhi), k slowest
    template<class F>
    void forCut
    (
        const Foam::cartesianGrid::box& b,
        const Foam::label jlo,
        const Foam::label jhi,
        F f
    )
    {
        for (Foam::label k = b.start.z(); k < b.start.z() + b.size.z(); ++k)
        {
            for (Foam::label j = jlo; j < jhi; ++j)
            {
                for (Foam::label i = b.start.x(); i < b.start.x() + b.size.x(); ++i)
                {
                    f(i, j, k);
                }
            }
        }
    }

    // Thomas algorithm on rows [j0, N) with constant off-diagonals c; the
    // row j0 - 1, if any, is a known zero
    template<class Type>
    void thomas
    (
        const Foam::label j0,
        const Foam::scalar c,
        const Foam::List<Foam::scalar>& diag,
        Foam::List<Foam::scalar>& work,
        Foam::List<Type>& rhs
    )
    {
        const Foam::label N = diag.size();
        Foam::scalar beta = diag[j0];
        rhs[j0] /= beta;
        for (Foam::label j = j0 + 1; j < N; ++j)
        {
            work[j] = c/beta;
            beta = diag[j] - c*work[j];
            rhs[j] = (rhs[j] - c*rhs[j - 1])/beta;
        }
        for (Foam::label j = N - 2; j >= j0; --j)
        {
            rhs[j] -= work[j + 1]*rhs[j + 1];
        }
    }
}


void Foam::poissonFFT::moveBoxesSlabs(scalarField& field, const bool toSlabs) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const List<cartesianGrid::box>& boxes = grid_.procBoxes();

    // The part of box owner p's box in slab owner q's planes
    auto cut = [&](label p, label q, label& jlo, label& jhi)
    {
        const cartesianGrid::box& b = boxes[p];
        jlo = max(b.start.y(), share(Ny_, nProcs, q));
        jhi = min(b.start.y() + b.size.y(), share(Ny_, nProcs, q + 1));
        return jlo < jhi && b.size.x() > 0 && b.size.z() > 0;
    };
    auto slabIndex = [&](label i, label j, label k)
    {
        return (j - J0_)*Nz_*Nx_ + k*Nx_ + i;
    };
    auto cellIndex = [&](label i, label j, label k)
    {
        return grid_.cellLabel(labelVector(i, j, k));
    };

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    label jlo, jhi;

    // Send: the box owner its cells (to slabs), or the slab owner its planes
    for (label q = 0; q < nProcs; ++q)
    {
        const label boxOwner = toSlabs ? me : q;
        const label slabOwner = toSlabs ? q : me;
        if (!cut(boxOwner, slabOwner, jlo, jhi))
        {
            continue;
        }
        if (q == me)
        {
            forCut(boxes[me], jlo, jhi, [&](label i, label j, label k)
            {
                if (toSlabs)
                {
                    slab_[slabIndex(i, j, k)] = field[cellIndex(i, j, k)];
                }
                else
                {
                    field[cellIndex(i, j, k)] = slab_[slabIndex(i, j, k)];
                }
            });
            continue;
        }
        List<double> buf(boxes[boxOwner].size.x()*(jhi - jlo)*boxes[boxOwner].size.z());
        label n = 0;
        forCut(boxes[boxOwner], jlo, jhi, [&](label i, label j, label k)
        {
            buf[n++] = toSlabs ? field[cellIndex(i, j, k)] : slab_[slabIndex(i, j, k)];
        });
        UOPstream os(q, pBufs);
        os << buf;
    }

    pBufs.finishedSends();

    for (label p = 0; p < nProcs; ++p)
    {
        const label boxOwner = toSlabs ? p : me;
        const label slabOwner = toSlabs ? me : p;
        if (p == me || !cut(boxOwner, slabOwner, jlo, jhi))
        {
            continue;
        }
        UIPstream is(p, pBufs);
        const List<double> buf(is);
        label n = 0;
        forCut(boxes[boxOwner], jlo, jhi, [&](label i, label j, label k)
        {
            if (toSlabs)
            {
                slab_[slabIndex(i, j, k)] = buf[n++];
            }
            else
            {
                field[cellIndex(i, j, k)] = buf[n++];
            }
        });
    }
}


void Foam::poissonFFT::moveSlabsColumns(const bool toColumns) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label C = Nz_*Nxh_;

    // Planes of slab owner p and wavenumbers of column owner q
    auto range = [&](label p, label q, label& j0, label& j1, label& c0, label& c1)
    {
        j0 = share(Ny_, nProcs, p);
        j1 = share(Ny_, nProcs, p + 1);
        c0 = share(C, nProcs, q);
        c1 = share(C, nProcs, q + 1);
        return j0 < j1 && c0 < c1;
    };
    auto specAt = [&](label j, label s) -> complex&
    {
        return spectrum_[(j - J0_)*C + s];
    };
    auto colAt = [&](label j, label s) -> complex&
    {
        return columns_[(s - C0_)*Ny_ + j];
    };

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    label j0, j1, c0, c1;

    for (label q = 0; q < nProcs; ++q)
    {
        const label slabOwner = toColumns ? me : q;
        const label colOwner = toColumns ? q : me;
        if (!range(slabOwner, colOwner, j0, j1, c0, c1))
        {
            continue;
        }
        if (q == me)
        {
            for (label j = j0; j < j1; ++j)
            {
                for (label s = c0; s < c1; ++s)
                {
                    if (toColumns) colAt(j, s) = specAt(j, s);
                    else specAt(j, s) = colAt(j, s);
                }
            }
            continue;
        }
        List<double> buf(2*(j1 - j0)*(c1 - c0));
        label n = 0;
        for (label j = j0; j < j1; ++j)
        {
            for (label s = c0; s < c1; ++s)
            {
                const complex v(toColumns ? specAt(j, s) : colAt(j, s));
                buf[n++] = v.real();
                buf[n++] = v.imag();
            }
        }
        UOPstream os(q, pBufs);
        os << buf;
    }

    pBufs.finishedSends();

    for (label p = 0; p < nProcs; ++p)
    {
        const label slabOwner = toColumns ? p : me;
        const label colOwner = toColumns ? me : p;
        if (p == me || !range(slabOwner, colOwner, j0, j1, c0, c1))
        {
            continue;
        }
        UIPstream is(p, pBufs);
        const List<double> buf(is);
        label n = 0;
        for (label j = j0; j < j1; ++j)
        {
            for (label s = c0; s < c1; ++s)
            {
                const complex v(buf[n], buf[n + 1]);
                n += 2;
                if (toColumns) colAt(j, s) = v;
                else specAt(j, s) = v;
            }
        }
    }
}


void Foam::poissonFFT::solveColumns
(
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular
) const
{
    using constant::mathematical::twoPi;

    const scalar cy = coeffs.y();
    const bool yPeriodic = grid_.periodic(vector::Y) && Ny_ > 1;

    List<scalar> diag(Ny_), work(Ny_), z(Ny_);
    List<complex> r(Ny_);

    for (label s = C0_; s < C1_; ++s)
    {
        const label m = s % Nxh_;
        const label n = s / Nxh_;

        // The x and z neighbours of a Fourier mode are the mode itself
        const scalar lambda =
            2*coeffs.x()*std::cos(twoPi*m/Nx_)
          + 2*coeffs.z()*std::cos(twoPi*n/Nz_);

        complex* col = &columns_[(s - C0_)*Ny_];
        for (label j = 0; j < Ny_; ++j)
        {
            r[j] = col[j];
            diag[j] = layerDiag[j] + lambda;
        }

        if (singular && m == 0 && n == 0)
        {
            // Pure Laplacian, mean mode: remove the mean (compatibility),
            // fix x_0 = 0, then return the zero-mean solution
            complex mean(0);
            for (label j = 0; j < Ny_; ++j) mean += r[j];
            mean /= scalar(Ny_);
            for (label j = 0; j < Ny_; ++j) r[j] -= mean;

            if (Ny_ > 1)
            {
                thomas(1, cy, diag, work, r);
            }
            r[0] = 0;
            mean = 0;
            for (label j = 0; j < Ny_; ++j) mean += r[j];
            mean /= scalar(Ny_);
            for (label j = 0; j < Ny_; ++j) r[j] -= mean;
        }
        else if (!yPeriodic)
        {
            thomas(0, cy, diag, work, r);
        }
        else
        {
            // Cyclic tridiagonal, Sherman-Morrison (corners cy)
            const scalar gamma = -diag[0];
            diag[0] -= gamma;
            diag[Ny_ - 1] -= cy*cy/gamma;
            thomas(0, cy, diag, work, r);
            for (label j = 0; j < Ny_; ++j) z[j] = 0;
            z[0] = gamma;
            z[Ny_ - 1] = cy;
            thomas(0, cy, diag, work, z);
            const complex fact =
                (r[0] + cy*r[Ny_ - 1]/gamma)/(1 + z[0] + cy*z[Ny_ - 1]/gamma);
            for (label j = 0; j < Ny_; ++j) r[j] -= fact*z[j];
        }

        for (label j = 0; j < Ny_; ++j)
        {
            col[j] = r[j];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poissonFFT::poissonFFT(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, poissonFFT>(mesh),
    grid_(cartesianGrid::New(mesh)),
    Nx_(grid_.nCells().x()),
    Ny_(grid_.nCells().y()),
    Nz_(grid_.nCells().z()),
    Nxh_(Nx_/2 + 1),
    forward_(nullptr),
    backward_(nullptr)
{
    for (const direction d : {vector::X, vector::Z})
    {
        if (!grid_.periodic(d) && grid_.nCells()[d] > 1)
        {
            FatalErrorInFunction
                << "The FFT Poisson solver needs periodic (cyclic) x and z"
                << " boundaries, or a single cell across; direction "
                << (d == vector::X ? "x" : "z") << " is not periodic."
                << " Use GAMG or PCG for this case." << exit(FatalError);
        }
    }
    if (grid_.periodic(vector::Y) && Ny_ == 2)
    {
        FatalErrorInFunction
            << "The FFT Poisson solver needs at least 3 cells across a"
            << " periodic y direction" << exit(FatalError);
    }

    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    J0_ = share(Ny_, nProcs, me);
    J1_ = share(Ny_, nProcs, me + 1);
    C0_ = share(Nz_*Nxh_, nProcs, me);
    C1_ = share(Nz_*Nxh_, nProcs, me + 1);

    const labelUList& l = mesh.lduAddr().lowerAddr();
    const labelUList& u = mesh.lduAddr().upperAddr();
    faceDir_.setSize(l.size());
    forAll(l, facei)
    {
        const labelVector step(grid_.ijk(u[facei]) - grid_.ijk(l[facei]));
        faceDir_[facei] = step.x() ? 0 : (step.y() ? 1 : 2);
    }
    cellLayer_.setSize(mesh.nCells());
    forAll(cellLayer_, celli)
    {
        cellLayer_[celli] = grid_.ijk(celli).y();
    }
    patchDir_.setSize(mesh.boundaryMesh().size(), -1);
    forAll(mesh.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        if (pp.size())
        {
            patchDir_[patchi] = findMax(cmptMag(pp.faceAreas()[0]));
        }
    }

    const label nPlanes = J1_ - J0_;
    slab_.setSize(nPlanes*Nz_*Nx_);
    spectrum_.setSize(nPlanes*Nz_*Nxh_);
    columns_.setSize((C1_ - C0_)*Ny_);

    if (nPlanes)
    {
        const int n[2] = {int(Nz_), int(Nx_)};
        double* in = slab_.data();
        fftw_complex* out = reinterpret_cast<fftw_complex*>(spectrum_.data());
        forward_ = fftw_plan_many_dft_r2c
        (
            2, n, nPlanes, in, nullptr, 1, Nz_*Nx_,
            out, nullptr, 1, Nz_*Nxh_, FFTW_MEASURE
        );
        backward_ = fftw_plan_many_dft_c2r
        (
            2, n, nPlanes, out, nullptr, 1, Nz_*Nxh_,
            in, nullptr, 1, Nz_*Nx_, FFTW_MEASURE
        );
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::poissonFFT::~poissonFFT()
{
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poissonFFT::solve
(
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular,
    const scalarField& b,
    scalarField& x
) const
{
    x = b;
    moveBoxesSlabs(x, true);
    if (forward_) fftw_execute(forward_);
    moveSlabsColumns(true);
    solveColumns(coeffs, layerDiag, singular);
    moveSlabsColumns(false);
    if (backward_) fftw_execute(backward_);
    const scalar scale = 1.0/(Nx_*Nz_);
    for (double& v : slab_)
    {
        v *= scale;
    }
    moveBoxesSlabs(x, false);
}


// ************************************************************************* //
