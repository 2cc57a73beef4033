// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::cartesianStage

Description
    The operations of one Runge-Kutta stage of ibmDemFoam written on the
    (i,j,k) structure of a cartesianGrid, with the Helmholtz and Poisson
    equations solved directly by poissonFFT: the fast path of the solver
    (fvSolution RK3 { operators cartesian; }).

    With convection linear it computes what OpenFOAM's generic operators
    compute on this grid (Gauss linear convection, orthogonal laplacian,
    Gauss linear gradient, linear face interpolation), identical to
    round-off, with one pass over the cells per operation and no matrix
    assembly; its default convection, fourthOrder, has no generic
    counterpart (the drag of a sphere carried across the grid at D/dx 10:
    +0.6% against linear's +6.5%, tests/validation/galileanSettling):
      - explicit terms: convection -div(phi, U), with explicit viscous
        terms also nu lap(U), the RK3 weights gamma and zeta, the driving
        pressure gradient and the forcing;
      - the momentum update: Crank-Nicolson (1/dt - alpha nu lap) u = rhs,
        one direct solve per component, or explicit; then -2 alpha dt
        grad(p);
      - the projection: face fluxes of u*, lap(psi) = div(phi*)/(2 alpha dt)
        solved directly, the flux and cell corrections, p += psi.

    The fields stay OpenFOAM fields (U, p, phi, psi): they are gathered into
    arrays with one ghost layer, filled from the boundary patches (coupled
    patches: the neighbour cells; others: 2 u_b - u_c, so that the face
    value is the boundary value and the face gradient the patch snGrad),
    and written back.  Walls enter the implicit operators through the patch
    fields' gradientInternalCoeffs, which must be uniform over each patch
    (noSlip, slip, zeroGradient, fixedValue).

    Between the stages U and phi are changed by these calls only (and by
    the drivingForce between solveMomentum and fluxAndDivergence): the
    ghosted copies are kept from one stage to the next.

    Needs the grid poissonFFT accepts: periodic in x and z (or one cell
    thick there), walls, free slip or periodic in y.

Usage
    system/fvSolution:
    \verbatim
    RK3
    {
        viscousScheme   crankNicolson;  // or explicit
        operators       cartesian;      // or generic (fvm/fvc and the
                                        // fvSolution solvers p and U)
        pRefCell        0;
        pRefValue       0;
        convection      fourthOrder;    // optional: fourthOrder (default):
                                        // (7 u_P + 7 u_N - u_PP - u_NN)/12,
                                        // inside and across coupled patches,
                                        // linear at walls; linear: the mean
                                        // of the two cells, which conserves
                                        // kinetic energy; or cubic: the face
                                        // value of fvSchemes div(phi,U)
                                        // Gauss cubic,
                                        // (9 u_P + 9 u_N - u_PP - u_NN)/16
    }
    \endverbatim
    In the solver (see explicitTerms.H, forcing.H, momentum.H and
    projection.H of ibmDemFoam)
    \verbatim
    cartesianStage ops(mesh);
    ops.explicitTerms(U, phi, gradP, nu, stage, dt, crankNicolson);
    ops.predictor(p, nu, stage, dt, crankNicolson, uTilde);   // forcing
    ops.solveMomentum(U, p, fIbm, forcing, nu, stage, dt, crankNicolson);
    ops.fluxAndDivergence(U, dtk);
    ops.solvePressure(psi, refCell);
    ops.correct(U, p, psi, phi, dtk, stage == lowStorageRK3::nStages - 1);
    \endverbatim

SourceFiles
    cartesianStage.C
    cartesianStageOperators.C

\*---------------------------------------------------------------------------*/

#ifndef cartesianStage_H
#define cartesianStage_H

#include "volFields.H"
#include "surfaceFields.H"
#include "cartesianGrid.H"
#include "poissonFFT.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cartesianStage
{
    //- A boundary patch as seen from the arrays
    struct patchMap
    {
        label patchi;
        direction dir;
        //- 0: the patch closes the box below, 1: above
        label side;
        bool coupled;
        //- Ghost array index of each face
        labelList ghost;
    };

    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;
        const poissonFFT& fft_;

        //- Ghosted box: strides of i, j, k and the size
        FixedList<label, 3> stride_;
        label nGhosted_;

        //- 1/h and 1/h^2 per direction, zero across an empty one
        vector rh_, rh2_;

        //- Face area normal to each direction
        vector area_;

        //- Array index of each local cell
        labelList arrayIndex_;

        //- Runs of cells consecutive both in cell order and in the arrays
        //  (the x rows of a blockMesh grid): the unit of the stencil loops,
        //  so that their inner loops are contiguous and vectorise
        struct cellRun
        {
            label cell;
            label index;
            label size;
        };
        std::vector<cellRun> runs_;

        //- Internal faces: direction, array index of the cell above the
        //  face (fluxes are stored at the cell above) and orientation
        labelList faceDir_;
        labelList faceArray_;
        scalarList faceSign_;

        List<patchMap> patches_;

        // Work arrays

            //- Ghosted copies of U (per component) and of p or psi
            FixedList<scalarField, 3> U_;
            scalarField s_;

            //- Face fluxes in +d through the lower d-face of each cell
            FixedList<scalarField, 3> flux_;

            //- Stage right-hand sides (cell order) and R of the stage before
            FixedList<scalarField, 3> rhs_;
            FixedList<scalarField, 3> Rold_;

            //- Divergence of the face fluxes (cell order) and its max
            scalarField div_;
            scalar maxDivBefore_;

            //- U_ and flux_ hold U and phi as the last correct() left them
            bool current_;

        //- RK3 convection: 0 linear, 1 cubic (the face values of OpenFOAM's
        //  Gauss cubic, (9 u_P + 9 u_N - u_PP - u_NN)/16), 2 fourthOrder
        //  ((7 u_P + 7 u_N - u_PP - u_NN)/12: the fourth-order central
        //  difference for a uniform carrier velocity)
        unsigned char convection_;

            //- cubic, fourthOrder: the undivided central differences
            //  u(+d) - u(-d) of each component along each direction d
            //  (ghosted: the coupled patches' neighbour cells, the cell
            //  itself across a wall)
            FixedList<FixedList<scalarField, 3>, 3> D_;

            //- cubic, fourthOrder: the differences of the cells next to
            //  coupled patches, for their exchange (made at first use)
            autoPtr<volTensorField> differences_;


    // Private Member Functions

        void indexCells();
        void indexFaces();

        //- Ghost values of a patch
        template<class Type>
        static tmp<Field<Type>> ghostValues
        (
            const fvPatchField<Type>& pf,
            const patchMap& pm
        );

        //- Ghosted copy of a field's components; the ghosts only
        void gather(const volVectorField& vf);
        void gatherGhosts(const volVectorField& vf);
        void gather(const volScalarField& sf);

        //- Face fluxes <-> phi
        void gatherFlux(const surfaceScalarField& phi);
        void scatterFlux(surfaceScalarField& phi) const;

        //- Face fluxes of U_ (all faces of the box)
        void faceFluxes();

        //- cubic, fourthOrder: D_ from U_, and its ghosts
        void centralDifferences();

        //- div_ = div(flux_)/dtk (dtk = 0: div itself); returns max |div|
        scalar divergence(const scalar dtk);

        //- Per y-layer diagonal and per-cell boundary source of
        //  -c lap(f) for one component (gradientInternal/BoundaryCoeffs)
        template<class Type>
        bool wallCoeffs
        (
            const GeometricField<Type, fvPatchField, volMesh>& f,
            const direction cmpt,
            const scalar c,
            scalarList& layerDiag,
            scalarField& source
        ) const;


public:

    //- Runtime type information
    ClassName("cartesianStage");


    // Constructors

        //- Construct for a mesh the grid layer and poissonFFT accept
        explicit cartesianStage(const fvMesh& mesh);

        //- No copy construct
        cartesianStage(const cartesianStage&) = delete;

        //- No copy assignment
        void operator=(const cartesianStage&) = delete;


    // Member Functions

        //- The RK3 stability limit of the convection, on the Courant number
        //  dt sum_d |u_d|/h_d: sqrt(3) over the largest modified wavenumber
        //  of its face values (linear 1.73, cubic 1.36, fourthOrder 1.26)
        scalar courantLimit() const;

        //- Right-hand side of the momentum step; explicit viscous scheme:
        //  all of the stage's explicit update
        void explicitTerms
        (
            const volVectorField& U,
            const surfaceScalarField& phi,
            const vector& gradP,
            const scalar nu,
            const label stage,
            const scalar dt,
            const bool crankNicolson
        );

        //- The explicit predictor of the immersed-boundary forcing (after
        //  explicitTerms): u~ = u + dt (explicit terms + 2 alpha nu lap(u)
        //  with Crank-Nicolson) - 2 alpha dt grad(p), cell values
        void predictor
        (
            const volScalarField& p,
            const scalar nu,
            const label stage,
            const scalar dt,
            const bool crankNicolson,
            vectorField& uTilde
        );

        //- u* from the right-hand side and the forcing (when forced),
        //  minus 2 alpha dt grad(p)
        void solveMomentum
        (
            volVectorField& U,
            const volScalarField& p,
            const volVectorField& fIbm,
            const bool forced,
            const scalar nu,
            const label stage,
            const scalar dt,
            const bool crankNicolson
        );

        //- Face fluxes of u* and their divergence / dtk (Poisson source)
        void fluxAndDivergence(const volVectorField& U, const scalar dtk);

        //- Solve lap(psi) = div/dtk; psi = 0 at refCell (-1: not here)
        void solvePressure(volScalarField& psi, const label refCell);

        //- Correct the fluxes and U with psi, p += psi; phi is written
        //  from the fluxes when updatePhi (the last stage: nothing reads
        //  phi between stages)
        void correct
        (
            volVectorField& U,
            volScalarField& p,
            volScalarField& psi,
            surfaceScalarField& phi,
            const scalar dtk,
            const bool updatePhi
        );

        //- max |div(phi*)| of the last projection, and after it
        scalar maxDivBefore() const
        {
            return maxDivBefore_;
        }

        scalar maxDivAfter();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
