// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    poissonFFT: the pencil path, for decompositions split in x only or in z
    only.  Each box holds all of y and all of the other periodic direction r:
    real-to-complex in r locally, one exchange to all of the split
    direction a for a range of r-wavenumbers, complex-to-complex in a,
    tridiagonal in y, and back the same way (two exchanges per solve
    instead of the slab path's four)
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"
#include "processorBoxes.H"
#include "UPstream.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // n rows of len values, from rows srcStride apart to rows dstStride
    // apart (a y-layer into a tile and back)
    template<class T>
    inline void copyRows
    (
        const T* src,
        const Foam::label srcStride,
        T* dst,
        const Foam::label dstStride,
        const Foam::label n,
        const Foam::label len
    )
    {
        for (Foam::label r = 0; r < n; ++r)
        {
            const T* row = src + srcStride*r;
            std::copy(row, row + len, dst + dstStride*r);
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::poissonFFT::pencilDirection() const
{
    const label nProcs = Pstream::nProcs();
    if (nProcs == 1)
    {
        return -1;
    }

    // The boxes are known on every processor: the same answer everywhere.
    // One periodic direction r complete in every box, the other (a) split;
    // y split too (walls only) in equal groups of boxes sharing their planes
    const List<cartesianGrid::box>& boxes = processorBoxes::New(grid_.mesh()).boxes();
    bool xWhole = true, zWhole = true, ySplit = false;
    for (const cartesianGrid::box& b : boxes)
    {
        xWhole = xWhole && b.size.x() == Nx_;
        zWhole = zWhole && b.size.z() == Nz_;
        ySplit = ySplit || b.size.y() != Ny_;
        if (cmptMin(b.size) < 1)
        {
            return -1;
        }
    }
    if (xWhole == zWhole || (ySplit && grid_.periodic(vector::Y)))
    {
        return -1;
    }
    labelList inGroup(nProcs, Zero);
    forAll(boxes, p)
    {
        forAll(boxes, q)
        {
            if (boxes[q].start.y() == boxes[p].start.y())
            {
                ++inGroup[p];
                if (boxes[q].size.y() != boxes[p].size.y()) return -1;
            }
        }
        if (inGroup[p] != inGroup[0]) return -1;
    }

    // The plans stride through the cell fields: plain box order only (a
    // renumbered mesh takes the slab path, which copies runs of cells)
    const cartesianGrid::box& b = grid_.localBox();
    bool boxOrder = true;
    for (label k = 0; boxOrder && k < b.size.z(); ++k)
    {
        for (label j = 0; boxOrder && j < b.size.y(); ++j)
        {
            for (label i = 0; boxOrder && i < b.size.x(); ++i)
            {
                boxOrder =
                    grid_.cellLabel(b.start + labelVector(i, j, k))
                 == i + b.size.x()*(j + b.size.y()*k);
            }
        }
    }
    reduce(boxOrder, andOp<bool>());    // all or none take the path
    if (!boxOrder)
    {
        return -1;
    }
    return zWhole ? vector::X : vector::Z;
}


void Foam::poissonFFT::setPencils()
{
    const label me = Pstream::myProcNo();
    const direction a = pencilDir_;
    const direction r = a == vector::X ? vector::Z : vector::X;
    const labelVector& n = grid_.nCells();
    const List<cartesianGrid::box>& boxes = processorBoxes::New(grid_.mesh()).boxes();
    const cartesianGrid::box& myBox = boxes[me];
    Na_ = n[a];
    Nr_ = n[r];
    Nrh_ = Nr_/2 + 1;
    jStart_ = myBox.start.y();
    ny_ = myBox.size.y();

    // The pencil group: the boxes of this box's planes, in processor
    // order (the ranks of its communicator; all processors if y is whole)
    labelList group;
    forAll(boxes, p)
    {
        if (boxes[p].start.y() == jStart_) group.append(p);
    }
    nPencil_ = group.size();
    pencilRank_ = group.find(me);
    aStart_.setSize(nPencil_);
    aSize_.setSize(nPencil_);
    forAll(group, g)
    {
        aStart_[g] = boxes[group[g]].start[a];
        aSize_[g] = boxes[group[g]].size[a];
    }
    R0_ = share(Nrh_, nPencil_, pencilRank_);
    R1_ = share(Nrh_, nPencil_, pencilRank_ + 1);

    // Split in y too: the same lines in the other planes are held by the
    // boxes of the same rank in their groups (groups of equal size), which
    // solve them together (the layer solve); every processor allocates
    // its two communicators (MPI_Comm_create of disjoint groups)
    if (nPencil_ < Pstream::nProcs())
    {
        labelList column;
        forAll(boxes, p)
        {
            label rankInGroup = 0;
            for (label q = 0; q < p; ++q)
            {
                rankInGroup += boxes[q].start.y() == boxes[p].start.y();
            }
            if (rankInGroup == pencilRank_) column.append(p);
        }
        // (freed by UPstream::exit)
        pencilComm_ = UPstream::allocateCommunicator(UPstream::worldComm, group);
        layerComm_ = UPstream::allocateCommunicator(UPstream::worldComm, column);
        setChain(column);
    }

    // Box order, i fastest, then j, then k
    const label nx = myBox.size.x();
    sy_ = nx;
    sa_ = a == vector::X ? 1 : nx*ny_;
    sr_ = a == vector::X ? nx*ny_ : 1;

    const label na = aSize_[pencilRank_], nkr = R1_ - R0_;
    if (a == vector::X)
    {
        // A tile of one y-layer (Nr rows of na) and its spectrum
        slab_.setSize(na*Nr_);
        tileSpectrum_.setSize(na*Nrh_);
    }
    else
    {
        slab_.setSize(na*ny_*Nr_);
    }
    spectrum_.setSize(Nrh_*ny_*na);
    columns_.setSize(ny_*nkr*Na_);
    lambda_.setSize(nkr*Na_);
    beta_.setSize(nkr*Na_);
    work_.setSize(nkr*Na_*ny_);
    if (layerComm_ >= 0)
    {
        gWork_.setSize(nkr*Na_*ny_);
        hFirst_.setSize(nkr*Na_);
    }

    // The other processors' parts, as doubles: received on the way to
    // the columns, packed on the way back
    const label nOther = 2*nkr*ny_*(Na_ - na);
    sendBuf_.setSize(nOther);
    recvBuf_.setSize(nOther);
}


void Foam::poissonFFT::planPencils()
{
    const label na = aSize_[pencilRank_], nkr = R1_ - R0_;
    double* box = slab_.data();
    fftw_complex* spec = reinterpret_cast<fftw_complex*>(spectrum_.data());

    if (pencilDir_ == vector::X)
    {
        // Split in x: the na r lines of a tile (see pencilsForward), the
        // lines na apart, side by side
        const int n[1] = {int(Nr_)};
        fftw_complex* tile =
            reinterpret_cast<fftw_complex*>(tileSpectrum_.data());
        forward_ = fftw_plan_many_dft_r2c
        (
            1, n, na, box, nullptr, na, 1, tile, nullptr, na, 1, planning_
        );
        backward_ = fftw_plan_many_dft_c2r
        (
            1, n, na, tile, nullptr, na, 1, box, nullptr, na, 1, planning_
        );
    }
    else
    {
        // Split in z: the box's contiguous r rows, over all (j, a), into
        // the spectrum (kr, j, a), a fastest, so that each processor's
        // r-wavenumbers are one contiguous block
        const fftw_iodim toSpec[1] = {{int(Nr_), int(sr_), int(ny_*na)}};
        const fftw_iodim toSpecMany[2] =
            {{int(ny_), int(sy_), int(na)}, {int(na), int(sa_), 1}};
        forward_ = fftw_plan_guru_dft_r2c
        (
            1, toSpec, 2, toSpecMany, box, spec, planning_
        );
        const fftw_iodim toBox[1] = {{int(Nr_), int(ny_*na), int(sr_)}};
        const fftw_iodim toBoxMany[2] =
            {{int(ny_), int(na), int(sy_)}, {int(na), 1, int(sa_)}};
        backward_ = fftw_plan_guru_dft_c2r
        (
            1, toBox, 2, toBoxMany, spec, box, planning_
        );
    }

    // Columns (j, kr, a): contiguous a lines, in place
    if (nkr)
    {
        const int n[1] = {int(Na_)};
        fftw_complex* col = reinterpret_cast<fftw_complex*>(columns_.data());
        lineForward_ = fftw_plan_many_dft
        (
            1, n, ny_*nkr, col, nullptr, 1, Na_, col, nullptr, 1, Na_,
            FFTW_FORWARD, planning_
        );
        lineBackward_ = fftw_plan_many_dft
        (
            1, n, ny_*nkr, col, nullptr, 1, Na_, col, nullptr, 1, Na_,
            FFTW_BACKWARD, planning_
        );
    }
}


void Foam::poissonFFT::pencilsForward(const scalarField& b) const
{
    if (pencilDir_ == vector::X)
    {
        // The r lines (z) are the box's slowest index, L apart: one plan
        // across the whole box ran 3 times slower (128^3 box) than a copy
        // of each y-layer, row by row, into a tile in cache (na x Nr, the
        // rows na apart), its transform, and the spectrum's rows copied
        // back
        const label na = aSize_[pencilRank_], L = na*ny_;
        double* tile = slab_.data();
        const complex* tileSpec = tileSpectrum_.cdata();
        for (label j = 0; j < ny_; ++j)
        {
            copyRows(b.cdata() + na*j, L, tile, na, Nr_, na);
            fftw_execute(forward_);
            copyRows(tileSpec, na, spectrum_.data() + na*j, L, Nrh_, na);
        }
        return;
    }

    // The plan runs on b when FFTW's alignment of it is that of slab_ it
    // was planned on, else on a copy in slab_
    fftw_complex* spec = reinterpret_cast<fftw_complex*>(spectrum_.data());
    double* in = const_cast<double*>(b.cdata());
    if (fftw_alignment_of(in) == fftw_alignment_of(slab_.data()))
    {
        fftw_execute_dft_r2c(forward_, in, spec);
    }
    else
    {
        std::copy(b.cbegin(), b.cend(), slab_.begin());
        fftw_execute(forward_);
    }
}


void Foam::poissonFFT::pencilsBackward(scalarField& x) const
{
    if (pencilDir_ == vector::X)
    {
        // The reverse of pencilsForward's tiles
        const label na = aSize_[pencilRank_], L = na*ny_;
        const double* tile = slab_.cdata();
        complex* tileSpec = tileSpectrum_.data();
        for (label j = 0; j < ny_; ++j)
        {
            copyRows(spectrum_.cdata() + na*j, L, tileSpec, na, Nrh_, na);
            fftw_execute(backward_);
            copyRows(tile, na, x.data() + na*j, L, Nr_, na);
        }
        return;
    }

    fftw_complex* spec = reinterpret_cast<fftw_complex*>(spectrum_.data());
    if (fftw_alignment_of(x.data()) == fftw_alignment_of(slab_.data()))
    {
        fftw_execute_dft_c2r(backward_, spec, x.data());
    }
    else
    {
        fftw_execute(backward_);
        std::copy(slab_.cbegin(), slab_.cend(), x.begin());
    }
}


void Foam::poissonFFT::movePencils(const bool toColumns) const
{
    const label nProcs = nPencil_, me = pencilRank_;
    const label na = aSize_[me], nkr = R1_ - R0_;
    const int cb = sizeof(complex);

    // Processor q's r-wavenumbers are one block of the spectrum: sent
    // (to the columns) or received (back) in place.  The other side holds
    // them as (j, kr) rows of all of a: runs of each box's a count
    auto blockOf = [&](label q)
    {
        return spectrum_.data() + share(Nrh_, nProcs, q)*ny_*na;
    };
    auto nBlock = [&](label q)
    {
        return (share(Nrh_, nProcs, q + 1) - share(Nrh_, nProcs, q))*ny_*na;
    };

    // From a block (kr, j, a) of processor p's box into the columns, or
    // back
    auto unpack = [&](const complex* from, label p)
    {
        const label n = aSize_[p];
        for (label kr = 0; kr < nkr; ++kr)
        {
            for (label j = 0; j < ny_; ++j, from += n)
            {
                std::copy
                (
                    from, from + n,
                    columns_.data() + (j*nkr + kr)*Na_ + aStart_[p]
                );
            }
        }
    };
    auto pack = [&](complex* to, label p)
    {
        const label n = aSize_[p];
        for (label kr = 0; kr < nkr; ++kr)
        {
            for (label j = 0; j < ny_; ++j, to += n)
            {
                const complex* from =
                    columns_.cdata() + (j*nkr + kr)*Na_ + aStart_[p];
                std::copy(from, from + n, to);
            }
        }
    };

    // Byte sizes and offsets; the own part is copied, not sent
    List<int> sendSize(nProcs, 0), sendOffset(nProcs, 0);
    List<int> recvSize(nProcs, 0), recvOffset(nProcs, 0);
    const complex* spec = spectrum_.cdata();
    int o = 0;
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me) continue;
        const int inSpec = int(cb*nBlock(q));
        const int inBuf = int(cb*nkr*ny_*aSize_[q]);
        if (toColumns)
        {
            sendSize[q] = inSpec;
            sendOffset[q] = int(cb*(blockOf(q) - spec));
            recvSize[q] = inBuf;
            recvOffset[q] = o;
        }
        else
        {
            sendSize[q] = inBuf;
            sendOffset[q] = o;
            recvSize[q] = inSpec;
            recvOffset[q] = int(cb*(blockOf(q) - spec));
        }
        o += inBuf;
    }

    if (toColumns)
    {
        UPstream::allToAll
        (
            reinterpret_cast<const char*>(spec), sendSize, sendOffset,
            reinterpret_cast<char*>(recvBuf_.data()), recvSize, recvOffset,
            pencilComm_
        );
        for (label p = 0; p < nProcs; ++p)
        {
            if (p == me)
            {
                unpack(blockOf(me), me);
            }
            else
            {
                unpack
                (
                    reinterpret_cast<const complex*>
                    (
                        reinterpret_cast<const char*>(recvBuf_.cdata())
                      + recvOffset[p]
                    ),
                    p
                );
            }
        }
    }
    else
    {
        for (label q = 0; q < nProcs; ++q)
        {
            if (q == me)
            {
                pack(blockOf(me), me);
            }
            else
            {
                pack
                (
                    reinterpret_cast<complex*>
                    (
                        reinterpret_cast<char*>(sendBuf_.data())
                      + sendOffset[q]
                    ),
                    q
                );
            }
        }
        UPstream::allToAll
        (
            reinterpret_cast<const char*>(sendBuf_.cdata()),
            sendSize, sendOffset,
            reinterpret_cast<char*>(spectrum_.data()), recvSize, recvOffset,
            pencilComm_
        );
    }
}


void Foam::poissonFFT::transformLines(const bool forward) const
{
    if (R1_ > R0_)
    {
        fftw_execute(forward ? lineForward_ : lineBackward_);
    }
}


void Foam::poissonFFT::solveLines
(
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular
) const
{
    const label nkr = R1_ - R0_;
    if (nkr <= 0)
    {
        return;
    }

    // Line (kr, ka) at kr*Na + ka.  As solveColumns: the operator scaled
    // by Nx Nz, the size of the unnormalised transforms, and the x term
    // added first, so that the eigenvalues are the slab path's.  The a
    // transform has all Na wavenumbers: cos(2 pi m/Nx) is cosX_'s
    // cos(2 pi (Nx - m)/Nx) above Nx/2
    const scalar N = Nx_*Nz_;
    auto cx = [&](label m) { return cosX_[min(m, Nx_ - m)]; };
    for (label kr = 0; kr < nkr; ++kr)
    {
        for (label ka = 0; ka < Na_; ++ka)
        {
            const label m = pencilDir_ == vector::X ? ka : R0_ + kr;
            const label n = pencilDir_ == vector::X ? R0_ + kr : ka;
            lambda_[kr*Na_ + ka] =
                N*(2*coeffs.x()*cx(m) + 2*coeffs.z()*cosZ_[n]);
        }
    }
    if (layerComm_ >= 0)
    {
        eliminateLayers(columns_.data(), nkr*Na_, coeffs, layerDiag, singular && R0_ == 0);
        return;
    }
    const scalarList diag(N*layerDiag);
    solveBlock
    (
        columns_.data(), nkr*Na_, lambda_.cdata(), N*coeffs.y(), diag,
        singular && R0_ == 0
    );
}


// ************************************************************************* //