/*---------------------------------------------------------------------------*\
    poissonFFT, decomposition in x only: one transpose each way.
    Each processor holds whole z-y planes of its x range: real-to-complex
    FFTs in z there, a transpose to whole x lines of a range of z
    wavenumbers, complex FFTs in x, and the y lines are then local too.
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"
#include "UPstream.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::poissonFFT::pencilsApply() const
{
    // Every box whole in y and z, and enough z wavenumbers to share
    const label nProcs = Pstream::nProcs();
    if (nProcs == 1 || Nz_/2 + 1 < nProcs)
    {
        return false;
    }
    for (const cartesianGrid::box& b : grid_.procBoxes())
    {
        if (b.size.y() != Ny_ || b.size.z() != Nz_ || b.size.x() < 1)
        {
            return false;
        }
    }
    return true;
}


void Foam::poissonFFT::constructPencils()
{
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    const cartesianGrid::box& b = grid_.localBox();
    const label nxl = b.size.x();
    const label Nzh = Nz_/2 + 1;
    K0_ = share(Nzh, nProcs, me);
    K1_ = share(Nzh, nProcs, me + 1);
    const label nkz = K1_ - K0_;

    // Local order: x fastest, then y, then z
    pencilCells_.setSize(nxl*Ny_*Nz_);
    label n = 0;
    for (label k = 0; k < Nz_; ++k)
    {
        for (label j = 0; j < Ny_; ++j)
        {
            for (label i = 0; i < nxl; ++i)
            {
                pencilCells_[n++] =
                    grid_.cellLabel(labelVector(b.start.x() + i, j, k));
            }
        }
    }
    pencilReal_.setSize(nxl*Ny_*Nz_);
    pencilZ_.setSize(nxl*Ny_*Nzh);
    pencilX_.setSize(nkz*Ny_*Nx_);

    // z transforms: lines of stride nxl*Ny, one per (x, y)
    const int nz[1] = {int(Nz_)};
    const int lines = int(nxl*Ny_);
    fftw_complex* zc = reinterpret_cast<fftw_complex*>(pencilZ_.data());
    forward_ = fftw_plan_many_dft_r2c
    (
        1, nz, lines, pencilReal_.data(), nullptr, lines, 1,
        zc, nullptr, lines, 1, FFTW_MEASURE
    );
    backward_ = fftw_plan_many_dft_c2r
    (
        1, nz, lines, zc, nullptr, lines, 1,
        pencilReal_.data(), nullptr, lines, 1, FFTW_MEASURE
    );
    if (nkz)
    {
        // x transforms: contiguous lines, one per (kz, y)
        const int nx[1] = {int(Nx_)};
        fftw_complex* xc = reinterpret_cast<fftw_complex*>(pencilX_.data());
        xForward_ = fftw_plan_many_dft
        (
            1, nx, int(nkz*Ny_), xc, nullptr, 1, int(Nx_),
            xc, nullptr, 1, int(Nx_), FFTW_FORWARD, FFTW_MEASURE
        );
        xBackward_ = fftw_plan_many_dft
        (
            1, nx, int(nkz*Ny_), xc, nullptr, 1, int(Nx_),
            xc, nullptr, 1, int(Nx_), FFTW_BACKWARD, FFTW_MEASURE
        );
    }
}


void Foam::poissonFFT::transposePencils(const bool toX) const
{
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    const List<cartesianGrid::box>& boxes = grid_.procBoxes();
    const label Nzh = Nz_/2 + 1;
    const label nxMe = boxes[me].size.x();

    // The block of z-pencil owner p (x range) and x-pencil owner q (kz range)
    auto zRow = [&](label kz, label j) -> complex*
    {
        return &pencilZ_[(kz*Ny_ + j)*nxMe];
    };
    auto xRow = [&](label kz, label j, label p) -> complex*
    {
        return &pencilX_[((kz - K0_)*Ny_ + j)*Nx_ + boxes[p].start.x()];
    };

    labelList sendCount(nProcs, Zero), recvCount(nProcs, Zero);
    for (label q = 0; q < nProcs; ++q)
    {
        // toX: my x range's rows of q's wavenumbers; back: q's x range of mine
        const label kLo = toX ? share(Nzh, nProcs, q) : K0_;
        const label kHi = toX ? share(Nzh, nProcs, q + 1) : K1_;
        const label nx = toX ? nxMe : boxes[q].size.x();
        const label kLoR = toX ? K0_ : share(Nzh, nProcs, q);
        const label kHiR = toX ? K1_ : share(Nzh, nProcs, q + 1);
        const label nxR = toX ? boxes[q].size.x() : nxMe;
        sendCount[q] = 2*(kHi - kLo)*Ny_*nx;
        recvCount[q] = 2*(kHiR - kLoR)*Ny_*nxR;
    }
    reserveBuffers(sendCount, recvCount);

    complex* send = reinterpret_cast<complex*>(sendBuf_.data());
    for (label q = 0; q < nProcs; ++q)
    {
        const label kLo = toX ? share(Nzh, nProcs, q) : K0_;
        const label kHi = toX ? share(Nzh, nProcs, q + 1) : K1_;
        for (label kz = kLo; kz < kHi; ++kz)
        {
            for (label j = 0; j < Ny_; ++j)
            {
                const complex* a = toX ? zRow(kz, j) : xRow(kz, j, q);
                const label nx = toX ? nxMe : boxes[q].size.x();
                send = std::copy(a, a + nx, send);
            }
        }
    }
    allToAll(sendCount, recvCount);
    const complex* recv = reinterpret_cast<const complex*>(recvBuf_.cdata());
    for (label p = 0; p < nProcs; ++p)
    {
        const label kLo = toX ? K0_ : share(Nzh, nProcs, p);
        const label kHi = toX ? K1_ : share(Nzh, nProcs, p + 1);
        const label nx = toX ? boxes[p].size.x() : nxMe;
        for (label kz = kLo; kz < kHi; ++kz)
        {
            for (label j = 0; j < Ny_; ++j)
            {
                complex* a = toX ? xRow(kz, j, p) : zRow(kz, j);
                std::copy(recv, recv + nx, a);
                recv += nx;
            }
        }
    }
}


void Foam::poissonFFT::solvePencils
(
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular,
    const scalarField& b,
    scalarField& x
) const
{
    forAll(pencilCells_, n)
    {
        pencilReal_[n] = b[pencilCells_[n]];
    }
    fftw_execute(forward_);
    transposePencils(true);
    if (xForward_) fftw_execute(xForward_);

    if (lambda_.size() < Nx_) lambda_.setSize(Nx_);
    for (label kz = K0_; kz < K1_; ++kz)
    {
        for (label m = 0; m < Nx_; ++m)
        {
            lambda_[m] = 2*coeffs.x()*cosX_[m] + 2*coeffs.z()*cosZ_[kz];
        }
        solveBlock
        (
            &pencilX_[(kz - K0_)*Ny_*Nx_], Nx_, lambda_.cdata(), coeffs.y(),
            layerDiag, singular && kz == 0
        );
    }

    if (xBackward_) fftw_execute(xBackward_);
    transposePencils(false);
    fftw_execute(backward_);
    const scalar scale = 1.0/(Nx_*Nz_);
    forAll(pencilCells_, n)
    {
        x[pencilCells_[n]] = scale*pencilReal_[n];
    }
}


// ************************************************************************* //
