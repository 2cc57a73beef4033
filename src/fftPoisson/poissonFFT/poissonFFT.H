// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::poissonFFT

Description
    Direct solver of the constant-coefficient 7-point operator
        cx (x_{i-1} + x_{i+1}) + cy (x_{j-1} + x_{j+1}) + cz (x_{k-1} + x_{k+1})
      + D_j x = b
    (a Laplacian, or a Helmholtz operator, with any diagonal D_j that is
    uniform over each y-layer: wall rows, Sp terms) on a cartesianGrid
    periodic in x and z (or one cell thick there): real-to-complex FFTs in x
    and z, then one tridiagonal solve in y per wavenumber pair (cyclic when
    y is periodic).

    Parallel for every box decomposition the grid layer accepts, by one of
    three paths:
    - split in x only (simple (n 1 1)) or in z only (simple (1 1 n)), the
      cells of each box in plain box order (blockMesh): each box holds all
      of y and all of the other periodic direction r.  The box is
      transformed real-to-complex in r, one exchange gives each processor
      all of the split direction for a range of r-wavenumbers (all of y),
      which it transforms complex-to-complex and solves in y, and one
      exchange brings the result back (two exchanges per solve;
      poissonFFTPencil.C).  Split in y too (walls in y, (n m 1) or
      (1 m n)): the same within each group of boxes sharing their planes,
      and the y solves split over the groups as on the layer path;
    - split in y only (simple (1 n 1)) with walls in y, the cells of each
      box in plain box order: each box holds whole x-z planes, transformed
      in place; the tridiagonal solve in y is split over the processors
      (partition method): two small exchanges of the separators'
      equations and values, about 12 doubles per line (poissonFFTLayers.C);
    - any other decomposition (y splits with periodic y, splits in x and
      z such as (2 1 2), a renumbered cell order): the field is moved from
      the processor boxes to y-slabs (whole x-z planes), planes are
      transformed, the spectrum is moved to columns (whole y lines of a
      range of wavenumbers), and back (four exchanges; the box <-> slab
      moves vanish where the box is its slab).
    Each exchange is one MPI_Alltoallv (UPstream::allToAll).  FFTW plans
    are made once per mesh and reused.

    Solutions are fixed up to a constant: the caller sets the level.

    The FFTW plans are chosen by estimate (the default: the same plan in
    every run on every machine, so runs and restarts agree to the bit) or
    by measurement (FFTW times candidate plans at start-up: 10-25% faster
    solves; the choice, FFTW's wisdom, is kept in
    <case>/constant/fftwWisdom, processor<N>/constant in parallel, and
    reused, so later runs and restarts of the case plan the same and agree
    to the bit with each other).

Usage
    system/fvSolution (optional):
    \verbatim
    FFT
    {
        planning    estimate;   // or measure; default estimate
    }
    \endverbatim
    In code:
    \verbatim
    const poissonFFT& fft = poissonFFT::New(mesh);
    fft.solve(vector(cx, cy, cz), layerDiag, singular, b, x);
    \endverbatim

SourceFiles
    poissonFFT.C
    poissonFFTLayers.C
    poissonFFTPencil.C
    poissonFFTTridiagonal.C

\*---------------------------------------------------------------------------*/

#ifndef poissonFFT_H
#define poissonFFT_H

#include "cartesianGrid.H"
#include "Enum.H"
#include <complex>
#include <fftw3.h>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class poissonFFT
:
    public MeshObject<fvMesh, TopologicalMeshObject, poissonFFT>
{
public:

    //- The FFTW planning choices
    enum class planningType { estimate, measure };
    static const Enum<planningType> planningNames;

private:

    typedef std::complex<double> complex;

    // Private data

        const cartesianGrid& grid_;

        //- Global counts; Nxh = Nx/2 + 1 complex values per x line
        const label Nx_, Ny_, Nz_, Nxh_;

        //- This processor's y-slab [J0, J1) and column range [C0, C1)
        label J0_, J1_, C0_, C1_;

        //- Slab data (planes of Nz x Nx reals) and their spectrum.  Pencil
        //  path: a tile of one y-layer (split in x) or a copy of the box
        //  (split in z, when FFTW's alignment of the fields is not
        //  slab_'s), and the box's spectrum, (kr, j, a) with a fastest
        mutable List<double> slab_;
        mutable List<complex> spectrum_;

        //- Columns: Ny x nCols complex values, the columns fastest (so
        //  that the tridiagonal sweeps run over all columns at once).
        //  Pencil path: (j, kr, a) with a fastest
        mutable List<complex> columns_;

        //- Tridiagonal work: x-z eigenvalue, reciprocal pivot per column,
        //  eliminated upper band per column and layer
        mutable List<scalar> lambda_, beta_, work_;

        //- cos(2 pi m/Nx), cos(2 pi n/Nz)
        List<scalar> cosX_, cosZ_;

        //- A copy of size consecutive values from [from] to [to]
        struct run
        {
            label from;
            label to;
            label size;
        };

        //- Boxes <-> slabs, as runs of consecutive cells and slots (the
        //  x rows of a box): per processor q, this box's cells in q's
        //  planes (cell -> position in the message to q) and the slots of
        //  q's box in this slab (position in q's message -> slot), in one
        //  common order; this box's own part: cell -> slot
        List<std::vector<run>> boxRuns_, slabRuns_;
        std::vector<run> ownRuns_;

        //- Packed data of the exchanges
        mutable List<double> sendBuf_, recvBuf_;

        fftw_plan forward_;
        fftw_plan backward_;

        //- FFTW planning flag (system/fvSolution FFT { planning })
        unsigned planning_;

        //- The box is the slab, its cells in x-z plane order but for the
        //  plane index: the plans read and write the cell fields in place
        //  of slab_ (no box <-> slab moves)
        bool direct_;

        //- Pencil path (split in x only or z only): the split direction
        //  a (0 or 2), -1 on the slab path.  The other periodic direction
        //  r is complete in every box
        label pencilDir_;

        //- Layer path (split in y only, walls in y): the plane transforms
        //  are local and the tridiagonal solve is split over the
        //  processors (partition method, poissonFFTLayers.C)
        bool layers_;

        //- This box's planes [jStart_, jStart_ + ny_) (layer and pencil
        //  paths)
        label jStart_, ny_;

        //- Layer solves (the layer path, the pencil path split in y too):
        //  the communicator of the processors that hold the same lines in
        //  other planes (-1: none), their planes' starts and counts in its
        //  rank order, the ranks in plane order and this one's position
        label layerComm_;
        labelList layerStart_, layerSize_;
        labelList chain_;
        label chainPos_;

        //- Layer solves: the interior's response to the separator below
        //  (per row and line) and to the one above (first row)
        mutable List<scalar> gWork_, hFirst_;

        //- Layer solves: each member's part of recvBuf_, the separators of
        //  the lines solved here (per separator, per line), and the mean
        //  mode's line (on its solver)
        mutable labelList layerOffset_;
        mutable List<complex> sepValues_, meanLine_;

        //- Pencil path: the communicator of the boxes sharing this box's
        //  planes (all processors unless y is split), their count, and
        //  this processor's rank among them
        label pencilComm_, nPencil_, pencilRank_;

        //- Pencil path: counts of a and r, r-wavenumbers Nr/2 + 1
        label Na_, Nr_, Nrh_;

        //- Pencil path: this processor's r-wavenumbers [R0, R1)
        label R0_, R1_;

        //- Pencil path: start and count in a of every processor's box
        labelList aStart_, aSize_;

        //- Pencil path, split in z: strides of a, y and r in the cell order
        label sa_, sy_, sr_;

        //- Pencil path split in x: the spectrum of a tile (one y-layer of
        //  the box, in slab_)
        mutable List<complex> tileSpectrum_;

        //- Pencil path: complex-to-complex transforms in a of columns_
        fftw_plan lineForward_;
        fftw_plan lineBackward_;

        //- Direction (0, 1, 2) of each internal face and of each patch
        labelList faceDir_;
        List<labelList> facesByDir_;
        labelList cellLayer_;
        labelList patchDir_;


    // Private Member Functions

        static label share(label n, label nProcs, label proci);

        //- system/fvSolution FFT { planning }, checked
        static planningType readPlanning(const fvMesh& mesh);

        //- Slab path: buffers, box <-> slab runs, and whether direct_
        void setSlabs();

        //- Slab path: the FFTW plans of the planes
        void planSlabs();

        //- Build boxRuns_, slabRuns_ and ownRuns_
        void indexBoxesSlabs();

        //- Processor boxes -> y-slabs
        void toSlabs(const scalarField& b) const;

        //- Y-slabs -> processor boxes
        void fromSlabs(scalarField& x) const;

        //- Grow the exchange buffers to hold these counts of doubles
        void reserveBuffers
        (
            const labelList& sendCount,
            const labelList& recvCount
        ) const;

        //- MPI_Alltoallv of sendBuf_ into recvBuf_, doubles per processor
        void allToAll
        (
            const labelList& sendCount,
            const labelList& recvCount
        ) const;

        //- Slabs' spectrum <-> columns; toColumns false: the reverse
        void moveSlabsColumns(bool toColumns) const;

        //- Tridiagonal solves in y of nLines Fourier modes stored
        //  data[j*nLines + l], with x-z eigenvalues lambda[l]; line 0 is
        //  the singular mean mode when meanModeFirst
        void solveBlock
        (
            complex* data,
            const label nLines,
            const scalar* lambda,
            const scalar cy,
            const scalarList& layerDiag,
            const bool meanModeFirst
        ) const;

        //- Tridiagonal solve of every local column
        void solveColumns
        (
            const vector& coeffs,
            const scalarList& layerDiag,
            const bool singular
        ) const;


        //- The x-z eigenvalues of the plane wavenumbers [C0_, C1_) into
        //  lambda_
        void planeEigenvalues(const vector& coeffs) const;


        // Layer solves (poissonFFTLayers.C)

            //- Whether the layer path applies (the same on all processors)
            bool layerSplit() const;

            //- layerComm_'s members' planes and the chain; members: its
            //  processors in its rank order
            void setChain(const labelList& members);

            //- The layer path's chain, planes and buffers
            void setLayers();

            //- Eliminate the interior planes of the nLines lines in data
            //  (data[j*nLines + l], eigenvalues in lambda_) and pack the
            //  separators' equations into sendBuf_
            void eliminateLayers
            (
                complex* data,
                const label nLines,
                const vector& coeffs,
                const scalarList& layerDiag,
                const bool singular
            ) const;

            //- The first of the lines whose separators' system member
            //  (rank of layerComm_) solves; member count: the end
            label layerLines(const label nLines, const label member) const;

            //- The member that solves the singular mean mode (line 0)
            label meanSolver(const label nLines) const;

            //- toSolvers: each member's separator equations to the members
            //  that solve their lines; else the solved separators back to
            //  the members next to them
            void exchangeLayers
            (
                const label nLines,
                const bool singular,
                const bool toSolvers
            ) const;

            //- Solve the separators' systems of the lines solved here
            void solveSeparators
            (
                const label nLines,
                const vector& coeffs,
                const scalarList& layerDiag,
                const bool singular
            ) const;

            //- The interior from the separators next to this box
            void substituteLayers
            (
                complex* data,
                const label nLines,
                const vector& coeffs,
                const bool singular
            ) const;


        // Pencil path (poissonFFTPencil.C)

            //- The split direction when the pencil path applies, else -1
            label pencilDirection() const;

            //- Counts, ranges, strides and buffers of the pencil path
            void setPencils();

            //- The FFTW plans of the pencil path
            void planPencils();

            //- Real-to-complex in r of the box b into spectrum_
            void pencilsForward(const scalarField& b) const;

            //- Complex-to-real in r of spectrum_ into the box x
            void pencilsBackward(scalarField& x) const;

            //- Boxes' spectrum (spectrum_) <-> columns (columns_, all of a
            //  for this processor's r-wavenumbers); toColumns false: the
            //  reverse
            void movePencils(bool toColumns) const;

            //- Complex-to-complex transforms in a of columns_
            void transformLines(bool forward) const;

            //- Tridiagonal solve of every local (ka, kr) line; split in y
            //  too, its elimination (exchangeLayers and substituteLayers
            //  follow)
            void solveLines
            (
                const vector& coeffs,
                const scalarList& layerDiag,
                const bool singular
            ) const;


public:

    //- Runtime type information
    TypeName("poissonFFT");


    // Constructors

        explicit poissonFFT(const fvMesh& mesh);


    //- Destructor
    virtual ~poissonFFT();


    // Member Functions

        //- Direction (0, 1, 2) of each internal face
        const labelList& faceDirections() const
        {
            return faceDir_;
        }

        //- The internal faces of each direction
        const List<labelList>& facesByDirection() const
        {
            return facesByDir_;
        }

        //- Global y index of each local cell
        const labelList& cellLayers() const
        {
            return cellLayer_;
        }

        //- Number of y-layers
        label nLayers() const
        {
            return Ny_;
        }

        //- Normal direction of each patch (-1 for an empty patch here)
        const labelList& patchDirections() const
        {
            return patchDir_;
        }

        //- Solve for x given b (both local cell fields), with the
        //  off-diagonal coefficient per direction and the diagonal of each
        //  y-layer.  singular: a pure Laplacian, whose mean mode is fixed
        //  by removing the mean of b and returning a zero-mean solution
        void solve
        (
            const vector& coeffs,
            const scalarList& layerDiag,
            const bool singular,
            const scalarField& b,
            scalarField& x
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
