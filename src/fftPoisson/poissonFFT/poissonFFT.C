// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    poissonFFT: FFT in x and z, tridiagonal in y, on a cartesianGrid
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"
#include "processorBoxes.H"
#include "checkedInput.H"
#include "OSspecific.H"
#include "UPstream.H"
#include <algorithm>
#include "mathematicalConstants.H"
#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(poissonFFT, 0);
}

const Foam::Enum<Foam::poissonFFT::planningType>
Foam::poissonFFT::planningNames
({
    {planningType::estimate, "estimate"},
    {planningType::measure, "measure"},
});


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


Foam::poissonFFT::planningType Foam::poissonFFT::readPlanning
(
    const fvMesh& mesh
)
{
    const dictionary& dict = mesh.solutionDict().subOrEmptyDict("FFT");
    checkedInput::checkKeywords(dict, {"planning"});
    return dict.found("planning")
      ? checkedInput::getEnum(dict, "planning", planningNames)
      : planningType::estimate;
}


namespace
{
    // Wall time of the parts of the solves (debug switch poissonFFT 1)
    enum part { pBoxSlab, pFFT, pSlabCol, pTridiag, nParts };
    const char* partNames[nParts] =
        {"boxes <-> slabs", "FFTs", "slabs <-> columns", "tridiagonal"};
    double partTime[nParts] = {0, 0, 0, 0};
    Foam::label nSolves = 0;

    struct partClock
    {
        std::chrono::steady_clock::time_point t0;
        bool on;
        explicit partClock(bool on) : on(on) { if (on) t0 = now(); }
        static std::chrono::steady_clock::time_point now()
        {
            return std::chrono::steady_clock::now();
        }
        void stop(part p)
        {
            if (!on) return;
            const auto t1 = now();
            partTime[p] += std::chrono::duration<double>(t1 - t0).count();
            t0 = t1;
        }
    };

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
}


void Foam::poissonFFT::indexBoxesSlabs()
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const List<cartesianGrid::box>& boxes = processorBoxes::New(grid_.mesh()).boxes();

    // The part of box owner p's box in slab owner q's planes
    auto cut = [&](label p, label q, label& jlo, label& jhi)
    {
        const cartesianGrid::box& b = boxes[p];
        jlo = max(b.start.y(), share(Ny_, nProcs, q));
        jhi = min(b.start.y() + b.size.y(), share(Ny_, nProcs, q + 1));
        return jlo < jhi && b.size.x() > 0 && b.size.z() > 0;
    };
    auto slot = [&](label i, label j, label k)
    {
        return (j - J0_)*Nz_*Nx_ + k*Nx_ + i;
    };
    auto append = [](std::vector<run>& runs, label from, label to)
    {
        if
        (
            runs.size()
         && runs.back().from + runs.back().size == from
         && runs.back().to + runs.back().size == to
        )
        {
            ++runs.back().size;
        }
        else
        {
            runs.push_back({from, to, 1});
        }
    };

    boxRuns_.setSize(nProcs);
    slabRuns_.setSize(nProcs);
    label jlo, jhi;
    for (label q = 0; q < nProcs; ++q)
    {
        label pos = 0;
        if (cut(me, q, jlo, jhi))
        {
            forCut(boxes[me], jlo, jhi, [&](label i, label j, label k)
            {
                const label celli = grid_.cellLabel(labelVector(i, j, k));
                if (q == me)
                {
                    append(ownRuns_, celli, slot(i, j, k));
                }
                else
                {
                    append(boxRuns_[q], celli, pos++);
                }
            });
        }
        pos = 0;
        if (q != me && cut(q, me, jlo, jhi))
        {
            forCut(boxes[q], jlo, jhi, [&](label i, label j, label k)
            {
                append(slabRuns_[q], pos++, slot(i, j, k));
            });
        }
    }
}


namespace
{
    typedef std::vector<Foam::label> offsetList;

    // Values per processor of the runs, and their offsets in a buffer
    template<class Runs>
    Foam::labelList runSizes(const Runs& runs, offsetList& offset)
    {
        Foam::labelList n(runs.size(), Foam::Zero);
        offset.assign(runs.size() + 1, 0);
        forAll(runs, q)
        {
            for (const auto& r : runs[q]) n[q] += r.size;
            offset[q + 1] = offset[q] + n[q];
        }
        return n;
    }
}


void Foam::poissonFFT::toSlabs(const scalarField& b) const
{
    const double* src = b.cdata();
    double* slab = slab_.data();
    for (const run& r : ownRuns_)
    {
        std::copy(src + r.from, src + r.from + r.size, slab + r.to);
    }
    if (Pstream::nProcs() == 1)
    {
        return;
    }

    // The others: packed in processor order, one MPI_Alltoallv
    offsetList sendOffset, recvOffset;
    const labelList sendCount(runSizes(boxRuns_, sendOffset));
    const labelList recvCount(runSizes(slabRuns_, recvOffset));
    reserveBuffers(sendCount, recvCount);
    forAll(boxRuns_, q)
    {
        double* buf = sendBuf_.data() + sendOffset[q];
        for (const run& r : boxRuns_[q])
        {
            std::copy(src + r.from, src + r.from + r.size, buf + r.to);
        }
    }
    allToAll(sendCount, recvCount);
    forAll(slabRuns_, p)
    {
        const double* buf = recvBuf_.cdata() + recvOffset[p];
        for (const run& r : slabRuns_[p])
        {
            std::copy(buf + r.from, buf + r.from + r.size, slab + r.to);
        }
    }
}


void Foam::poissonFFT::fromSlabs(scalarField& x) const
{
    double* dst = x.data();
    const double* slab = slab_.cdata();
    for (const run& r : ownRuns_)
    {
        std::copy(slab + r.to, slab + r.to + r.size, dst + r.from);
    }
    if (Pstream::nProcs() == 1)
    {
        return;
    }

    // The reverse of toSlabs
    offsetList sendOffset, recvOffset;
    const labelList sendCount(runSizes(slabRuns_, sendOffset));
    const labelList recvCount(runSizes(boxRuns_, recvOffset));
    reserveBuffers(sendCount, recvCount);
    forAll(slabRuns_, p)
    {
        double* buf = sendBuf_.data() + sendOffset[p];
        for (const run& r : slabRuns_[p])
        {
            std::copy(slab + r.to, slab + r.to + r.size, buf + r.from);
        }
    }
    allToAll(sendCount, recvCount);
    forAll(boxRuns_, q)
    {
        const double* buf = recvBuf_.cdata() + recvOffset[q];
        for (const run& r : boxRuns_[q])
        {
            std::copy(buf + r.to, buf + r.to + r.size, dst + r.from);
        }
    }
}


void Foam::poissonFFT::reserveBuffers
(
    const labelList& sendCount,
    const labelList& recvCount
) const
{
    const label nSend = sum(sendCount), nRecv = sum(recvCount);
    if (sendBuf_.size() < nSend) sendBuf_.setSize(nSend);
    if (recvBuf_.size() < nRecv) recvBuf_.setSize(nRecv);
}


void Foam::poissonFFT::allToAll
(
    const labelList& sendCount,
    const labelList& recvCount
) const
{
    // Counts of doubles -> byte sizes and offsets
    const label nProcs = Pstream::nProcs();
    List<int> sendSize(nProcs), sendOffset(nProcs), recvSize(nProcs), recvOffset(nProcs);
    int so = 0, ro = 0;
    for (label p = 0; p < nProcs; ++p)
    {
        sendSize[p] = int(sendCount[p]*sizeof(double));
        recvSize[p] = int(recvCount[p]*sizeof(double));
        sendOffset[p] = so;
        recvOffset[p] = ro;
        so += sendSize[p];
        ro += recvSize[p];
    }
    UPstream::allToAll
    (
        reinterpret_cast<const char*>(sendBuf_.cdata()), sendSize, sendOffset,
        reinterpret_cast<char*>(recvBuf_.data()), recvSize, recvOffset
    );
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
    const label nc = C1_ - C0_;
    auto colAt = [&](label j, label s) -> complex&
    {
        return columns_[j*nc + s - C0_];
    };

    // Own block copied; the others packed row by row (each row a
    // contiguous run of wavenumbers on both sides), one MPI_Alltoallv
    label j0, j1, c0, c1;
    labelList sendCount(nProcs, Zero), recvCount(nProcs, Zero);
    for (label q = 0; q < nProcs; ++q)
    {
        const label slabOwner = toColumns ? me : q;
        const label colOwner = toColumns ? q : me;
        if (range(slabOwner, colOwner, j0, j1, c0, c1))
        {
            if (q == me)
            {
                for (label j = j0; j < j1; ++j)
                {
                    complex* a = &specAt(j, c0);
                    complex* b = &colAt(j, c0);
                    if (toColumns) std::copy(a, a + c1 - c0, b);
                    else std::copy(b, b + c1 - c0, a);
                }
                continue;
            }
            sendCount[q] = 2*(j1 - j0)*(c1 - c0);
        }
        const label recvSlab = toColumns ? q : me;
        const label recvCol = toColumns ? me : q;
        if (q != me && range(recvSlab, recvCol, j0, j1, c0, c1))
        {
            recvCount[q] = 2*(j1 - j0)*(c1 - c0);
        }
    }
    reserveBuffers(sendCount, recvCount);

    complex* send = reinterpret_cast<complex*>(sendBuf_.data());
    for (label q = 0; q < nProcs; ++q)
    {
        const label slabOwner = toColumns ? me : q;
        const label colOwner = toColumns ? q : me;
        if (q == me || !range(slabOwner, colOwner, j0, j1, c0, c1))
        {
            continue;
        }
        for (label j = j0; j < j1; ++j)
        {
            const complex* a = toColumns ? &specAt(j, c0) : &colAt(j, c0);
            send = std::copy(a, a + c1 - c0, send);
        }
    }
    allToAll(sendCount, recvCount);
    const complex* recv = reinterpret_cast<const complex*>(recvBuf_.cdata());
    for (label p = 0; p < nProcs; ++p)
    {
        const label slabOwner = toColumns ? p : me;
        const label colOwner = toColumns ? me : p;
        if (p == me || !range(slabOwner, colOwner, j0, j1, c0, c1))
        {
            continue;
        }
        for (label j = j0; j < j1; ++j)
        {
            complex* b = toColumns ? &colAt(j, c0) : &specAt(j, c0);
            std::copy(recv, recv + c1 - c0, b);
            recv += c1 - c0;
        }
    }
}


void Foam::poissonFFT::setSlabs()
{
    const label nProcs = Pstream::nProcs();
    const label nPlanes = J1_ - J0_;
    slab_.setSize(nPlanes*Nz_*Nx_);
    spectrum_.setSize(nPlanes*Nz_*Nxh_);
    // In serial the spectrum is already in column (j-major) layout
    columns_.setSize(nProcs > 1 ? (C1_ - C0_)*Ny_ : 0);
    lambda_.setSize(C1_ - C0_);
    beta_.setSize(C1_ - C0_);
    work_.setSize((C1_ - C0_)*Ny_);

    indexBoxesSlabs();

    // Direct: cell (i, j, k) of the box at i + Nx (j - J0 + nPlanes k)
    const cartesianGrid::box& b = grid_.localBox();
    direct_ =
        nPlanes && b.size.x() == Nx_ && b.size.z() == Nz_
     && b.start.y() == J0_ && b.size.y() == nPlanes;
    for (label k = 0; direct_ && k < Nz_; ++k)
    {
        for (label j = J0_; direct_ && j < J1_; ++j)
        {
            for (label i = 0; direct_ && i < Nx_; ++i)
            {
                direct_ = grid_.cellLabel(labelVector(i, j, k))
                    == i + Nx_*(j - J0_ + nPlanes*k);
            }
        }
    }
    reduce(direct_, andOp<bool>());     // all or none skip the collective moves
}


void Foam::poissonFFT::planSlabs()
{
    // Planes of Nz rows of Nx: the rows Nx nPlanes apart in a direct box
    const label nPlanes = J1_ - J0_;
    const int n[2] = {int(Nz_), int(Nx_)};
    const int embed[2] = {int(Nz_), int(direct_ ? Nx_*nPlanes : Nx_)};
    const int dist = direct_ ? Nx_ : Nz_*Nx_;
    double* in = slab_.data();
    fftw_complex* out = reinterpret_cast<fftw_complex*>(spectrum_.data());
    forward_ = fftw_plan_many_dft_r2c
    (
        2, n, nPlanes, in, embed, 1, dist,
        out, nullptr, 1, Nz_*Nxh_, planning_
    );
    backward_ = fftw_plan_many_dft_c2r
    (
        2, n, nPlanes, out, nullptr, 1, Nz_*Nxh_,
        in, embed, 1, dist, planning_
    );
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
    backward_(nullptr),
    planning_(FFTW_ESTIMATE),
    direct_(false),
    pencilDir_(-1),
    layers_(false),
    jStart_(0),
    ny_(Ny_),
    layerComm_(-1),
    chainPos_(0),
    pencilComm_(UPstream::worldComm),
    nPencil_(1),
    pencilRank_(0),
    Na_(0),
    Nr_(0),
    Nrh_(0),
    R0_(0),
    R1_(0),
    sa_(0),
    sy_(0),
    sr_(0),
    lineForward_(nullptr),
    lineBackward_(nullptr)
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
    facesByDir_.setSize(3);
    for (direction d = 0; d < 3; ++d)
    {
        facesByDir_[d] = findIndices(faceDir_, label(d));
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

    using constant::mathematical::twoPi;
    cosX_.setSize(Nxh_);
    forAll(cosX_, m) cosX_[m] = std::cos(twoPi*m/Nx_);
    cosZ_.setSize(Nz_);
    forAll(cosZ_, n) cosZ_[n] = std::cos(twoPi*n/Nz_);

    // Split in x only or z only: the pencil path (poissonFFTPencil.C)
    pencilDir_ = pencilDirection();
    if (pencilDir_ >= 0)
    {
        J0_ = J1_ = C0_ = C1_ = 0;
        setPencils();
    }
    else if ((layers_ = layerSplit()))
    {
        setLayers();
    }
    else
    {
        setSlabs();
    }
    if (debug)
    {
        Info<< "poissonFFT: "
            << (pencilDir_ >= 0 ? "pencil path" : layers_ ? "layer path, split in y" : "slab path")
            << (pencilDir_ == vector::X ? ", split in x" : "")
            << (pencilDir_ == vector::Z ? ", split in z" : "")
            << (pencilDir_ >= 0 && layerComm_ >= 0 ? " and y" : "") << endl;
    }

    if (J1_ > J0_ || pencilDir_ >= 0)
    {
        // FFTW_ESTIMATE: the same plan in every run, so that two runs and a
        // restart agree to the bit.  FFTW_MEASURE times its candidates at
        // start-up and may pick another algorithm each run (round-off
        // differences) unless it finds the last run's choice in the wisdom
        const fileName wisdom(mesh.time().path()/mesh.time().constant()/"fftwWisdom");
        const bool measure = readPlanning(mesh) == planningType::measure;
        if (measure && isFile(wisdom))
        {
            if (!fftw_import_wisdom_from_filename(wisdom.c_str()))
            {
                WarningInFunction
                    << "Cannot read the FFTW wisdom " << wisdom
                    << "; the plans are measured anew" << endl;
            }
        }
        planning_ = measure ? FFTW_MEASURE : FFTW_ESTIMATE;
        if (pencilDir_ >= 0)
        {
            planPencils();
        }
        else
        {
            planSlabs();
        }
        if (measure && !fftw_export_wisdom_to_filename(wisdom.c_str()))
        {
            WarningInFunction
                << "Cannot write the FFTW wisdom " << wisdom
                << ": later runs measure their plans anew" << endl;
        }
    }
    else
    {
        readPlanning(mesh);
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::poissonFFT::~poissonFFT()
{
    if (debug && nSolves)
    {
        Info<< "poissonFFT: wall time per solve over " << nSolves
            << " solves (rank " << Pstream::myProcNo() << "):";
        for (label p = 0; p < nParts; ++p)
        {
            Info<< ' ' << partNames[p] << ' ' << 1e3*partTime[p]/nSolves << " ms";
        }
        Info<< endl;
        Pout<< "poissonFFT timing:";
        for (label p = 0; p < nParts; ++p) Pout<< ' ' << partTime[p]/nSolves;
        Pout<< endl;
    }
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
    if (lineForward_) fftw_destroy_plan(lineForward_);
    if (lineBackward_) fftw_destroy_plan(lineBackward_);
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
    partClock clock(debug);
    ++nSolves;
    x.setSize(b.size());

    // Layer solves: the separators' equations to their solvers and the
    // solved separators back (timed as the slab <-> column exchange)
    auto separators = [&](const label nLines, const bool sing)
    {
        clock.stop(pTridiag);
        exchangeLayers(nLines, sing, true);
        clock.stop(pSlabCol);
        solveSeparators(nLines, coeffs, layerDiag, sing);
        clock.stop(pTridiag);
        exchangeLayers(nLines, sing, false);
        clock.stop(pSlabCol);
    };

    if (pencilDir_ >= 0)
    {
        // One exchange each way, timed as the slab <-> column exchange
        // (no box <-> slab moves)
        pencilsForward(b);
        clock.stop(pFFT);
        movePencils(true);
        clock.stop(pSlabCol);
        transformLines(true);
        clock.stop(pFFT);
        solveLines(coeffs, layerDiag, singular);
        clock.stop(pTridiag);
        if (layerComm_ >= 0 && R1_ > R0_)
        {
            // Split in y too: the rest of the layer solve
            separators((R1_ - R0_)*Na_, singular && R0_ == 0);
            substituteLayers
            (
                columns_.data(), (R1_ - R0_)*Na_, coeffs, singular && R0_ == 0
            );
            clock.stop(pTridiag);
        }
        transformLines(false);
        clock.stop(pFFT);
        movePencils(false);
        clock.stop(pSlabCol);
        pencilsBackward(x);
        clock.stop(pFFT);
        return;
    }

    fftw_complex* spec = reinterpret_cast<fftw_complex*>(spectrum_.data());

    // Direct: the plans run on b and x when FFTW's alignment of them is that
    // of slab_ they were planned on, else on a plain copy in slab_
    double* in = const_cast<double*>(b.cdata());
    const int align = fftw_alignment_of(slab_.data());
    const bool directIn = direct_ && fftw_alignment_of(in) == align;
    const bool directOut = direct_ && fftw_alignment_of(x.data()) == align;
    if (directIn)
    {
        fftw_execute_dft_r2c(forward_, in, spec);
    }
    else
    {
        if (direct_) std::copy(b.cbegin(), b.cend(), slab_.begin());
        else toSlabs(b);
        clock.stop(pBoxSlab);
        if (forward_) fftw_execute(forward_);
    }
    clock.stop(pFFT);
    if (layers_)
    {
        // The separators' exchange timed as the slab <-> column part
        complex* data = spectrum_.data();
        planeEigenvalues(coeffs);
        eliminateLayers(data, C1_, coeffs, layerDiag, singular);
        clock.stop(pTridiag);
        separators(C1_, singular);
        substituteLayers(data, C1_, coeffs, singular);
        clock.stop(pTridiag);
    }
    else
    {
        const bool transpose = Pstream::nProcs() > 1;
        if (transpose) moveSlabsColumns(true);
        clock.stop(pSlabCol);
        solveColumns(coeffs, layerDiag, singular);
        clock.stop(pTridiag);
        if (transpose) moveSlabsColumns(false);
        clock.stop(pSlabCol);
    }
    if (directOut)
    {
        fftw_execute_dft_c2r(backward_, spec, x.data());
        clock.stop(pFFT);
    }
    else
    {
        if (backward_) fftw_execute(backward_);
        clock.stop(pFFT);
        if (direct_) std::copy(slab_.cbegin(), slab_.cend(), x.begin());
        else fromSlabs(x);
        clock.stop(pBoxSlab);
    }
}


// ************************************************************************* //
