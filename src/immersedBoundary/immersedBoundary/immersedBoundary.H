/*---------------------------------------------------------------------------*\
Class
    Foam::immersedBoundary

Description
    Direct-forcing immersed boundaries for the spheres of a demCloud
    (Uhlmann 2005, with the multi-direct forcing of Breugem 2012 and
    Kempe & Froehlich 2012, and optionally Breugem's retraction of the
    markers by r_d h into the sphere).

    Each sphere carries sphereMarkers; at every Runge-Kutta stage correct()
    takes the explicit predictor u~ of the fluid and, nPasses times,
    interpolates it to the markers with the regularized delta kernel
    (deltaKernel: roma3, peskin4), adds dF = (U_d - U~)/dt to the markers'
    forces with U_d = u_c + omega_c x (X - x_c), spreads dF back to the
    cells and updates u~ += dt df (as the interpolation of u~ plus dt that
    of f: the field u~ itself is not changed).  The forcing f of all
    passes goes into the momentum step.  The same weights serve interpolation and spreading
    (exact adjoints); kernel cells outside the domain (beyond a wall) are
    left out of both.

    The hydrodynamic force on a sphere is -rhoF sum_l F_l dV_l and its
    torque -rhoF sum_l (X_l - x_c) x F_l dV_l (each stage's forcing enters
    the momentum with the whole dt).

    Spheres with given motion (held fixed: holdAll or the fixed flag, or
    moving with the cloud's prescribedMotion) take their markers once per
    step, at each stage's end time (x_c + u_c tau_k); the step's force and
    torque go to the cloud (particleCoupling::endStep), which moves the
    spheres once.

    Free spheres move at every stage: beginStage() takes them where the
    last stage left them and correct() forces the fluid towards their
    velocity; their particle equation (the stage's impulse from the marker
    forces and the fluid inside them, the virtual mass, the hand-over to
    the DEM) is particleCoupling's (src/coupling).

    Parallel: every processor holds the spheres whose kernel support
    reaches its box (the cloud's owned ones plus those sent by their owners
    once per step) and interpolates from its own cells only.  For a sphere
    shared by several processors each sends the partial sums of its
    markers to the others, which add them in the order of the processors;
    then all have the same marker forces, and each spreads into its own
    cells.  The messages go to the processors sharing spheres only, sized
    by those spheres' markers, and need no exchange of sizes.

    The defaults are what the validation measured best
    (tests/validation/stokesArray): with 2 passes and retraction 0.3 the
    drag converges at second order (first order on the surface); more
    passes lower the residual but not the error at a given D/dx.

Usage
    constant/immersedBoundaryProperties:
    \verbatim
    active      yes;        // no: the fluid solver alone, bit for bit
    cloud       particles;  // optional: the demCloud (default particles,
                            // constant/particlesProperties)
    kernel      roma3;      // optional: roma3 (default) or peskin4
    nPasses     2;          // optional: forcing passes per stage,
                            // [1, 20]; default 2
    retraction  0.3;        // optional: r_d, markers on the radius
                            // R - r_d h, [0, 0.5]; default 0.3 (0: on
                            // the surface)
    // The particle equation of free spheres reads its keywords from the
    // same file (particleCoupling.H): volumeSamples, virtualMass,
    // innerFluid
    \endverbatim
    In the solver (forcing.H; particleCoupling calls beginStage for free
    spheres):
    \verbatim
    immersedBoundary ibm(mesh, particleCoupling::keywords);
    ibm.attach(cloud);                       // at the start
    // given motion:
    ibm.beginStep(cloud, dt);                // once per step
    ibm.correct(uTilde, fIbm, stage, dt);    // each stage
    // free spheres, each stage:
    ibm.beginStage(cloud, dt);               // before the stage's forcing
    ibm.correct(uTilde, fIbm, stage, dt);
    ibm.report(Info);                        // each step
    \endverbatim

SourceFiles
    immersedBoundary.C
    immersedBoundaryForcing.C
    immersedBoundaryExchange.C
    immersedBoundaryIO.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "cartesianGrid.H"
#include "processorBoxes.H"
#include "deltaKernel.H"
#include "sphereMarkers.H"
#include "demCloud.H"
#include "PtrList.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary
{
public:

    //- A sphere as the forcing sees it this step
    struct body
    {
        label id;
        //- Processor owning it; its index in the cloud there (-1: not here)
        label owner;
        label local;
        scalar d;
        point x;
        vector U;
        vector omega;
        //- Does it move under the forces (a free sphere)?
        bool free;
        //- The global cell holding its centre (the order of the bodies)
        int64_t key;
        //- Its markers: shape, first marker, count
        label shape;
        label start;
        label nMarkers;
        //- Processors its kernels reach, and its owner, in increasing
        //  order; where its partial sums are in their buffers
        labelList procs;
        labelList offset;
    };

    //- Kernel cells of a marker: local box index per direction (already
    //  times the box strides) and weight (zero outside this box or the
    //  domain)
    struct markerKernel
    {
        label idx[3][deltaKernel::maxWidth];
        scalar w[3][deltaKernel::maxWidth];
    };


private:

    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;
        const processorBoxes& procBoxes_;

        //- constant/immersedBoundaryProperties (empty if absent)
        IOdictionary dict_;

        bool active_;
        word cloudName_;
        autoPtr<deltaKernel> kernel_;
        label nPasses_;
        scalar retraction_;

        //- Do the spheres move at every stage (free spheres in the cloud)?
        bool perStage_;

        //- Grid spacing (cubic cells) and 1/h^3
        scalar h_;
        scalar rCellVolume_;

        //- Cell label of each index of this processor's box; is it the
        //  index itself (blockMesh's order)?
        labelList cellOfBox_;
        bool direct_;

        //- Are the markers placed, and do the spheres stay where they are
        //  (same spheres as at the last placement, all at rest)?
        bool markersPlaced_;
        bool still_;

        //- Marker shapes, one per diameter
        DynamicList<scalar> shapeD_;
        PtrList<sphereMarkers> shapes_;

        //- This step's spheres, in the order of their ids
        DynamicList<body> bodies_;

        //- Step size of the step
        scalar dt_;

        // Markers of the stage (of all bodies, in order)

            DynamicField<vector> X_;
            DynamicField<vector> Ud_;
            DynamicField<scalar> dV_;
            //- Force of the stage [m/s^2] and a pass's interpolation
            DynamicField<vector> F_;
            DynamicField<vector> Ui_;
            //- The interpolation of the stage's predictor
            DynamicField<vector> U0_;
            DynamicList<markerKernel> kernel3_;

            //- Does the marker's kernel reach a cell of this processor?
            //  (not all of a shared sphere's markers do)
            DynamicList<bool> local_;

        // Exchange of partial sums

            //- Bodies shared with each processor, in id order
            labelListList shared_;
            List<scalarList> sendBuf_;
            List<scalarList> recvBuf_;
            label requests_;

            //- Markers of the shared bodies (they come first)
            label nSharedMarkers_;

        //- -sum_l F_l dV_l and -sum_l (X_l - x_c) x F_l dV_l of the step
        //  (given motion) or the stage (free spheres), per owned particle
        //  of the cloud
        vectorField force_;
        vectorField torque_;

        // Diagnostics

            scalar residualMax_;
            scalar residualRms_;
            label nMarkersOwned_;
            //- Wall time of: placement and exchange of spheres,
            //  interpolation and the exchange of partial sums, spreading;
            //  and of the waits for partial sums (part of the second)
            FixedList<scalar, 3> wallTime_;
            scalar waitTime_;
            scalar markerPasses_;


    // Private Member Functions

        //- Read and check the dictionary, which may hold otherKeywords too
        void readDict(const wordList& otherKeywords);

        //- Index of the marker shape of diameter d (made when new)
        label shapeOf(const scalar d);

        //- The range of cells the kernels of a sphere may reach this step
        void supportRange
        (
            const body& b,
            labelVector& lo,
            labelVector& hi
        ) const;

        //- Processors the body's kernels reach, and its owner
        void setProcs(body& b) const;

        //- Distance from a body's centre beyond which its kernels touch
        //  no cell centre, in each direction
        scalar supportReach(const body& b) const;

        //- Send the spheres to the processors they reach, through the
        //  cloud's neighbourExchange (widened to the kernels' reach); sort
        void distribute(demCloud& cloud);

        //- Buffers and offsets of the partial sums
        void setExchange();

        //- Kernel cells and weights of a point
        void kernelAt(const point& X, markerKernel& k) const;

        //- Interpolate u to the markers begin to end from this
        //  processor's cells (Ui_), for kernels N cells wide, cells in the
        //  box's order or mapped
        template<int N, bool Direct>
        void interpolate
        (
            const vectorField& u,
            const label begin,
            const label end
        );

        //- Send the partial sums of the shared bodies' markers (and post
        //  the receives); wait for them and complete the sums
        void sendPartialSums();
        void completePartialSums();

        //- Add the force density of the marker forces dF to f
        template<int N, bool Direct>
        void spread(const vectorField& dF, vectorField& f) const;

        //- spread() of the kernel's width and cell order
        void spreadAll(const vectorField& dF, vectorField& f) const;

        //- Interpolation of the kernel's width, and exchange
        void interpolateAll(const vectorField& u);

        //- Residual U_d - U~ of the owned bodies' markers (Ui_)
        void residual();

        //- The bodies of the cloud's particles (owned, and those others
        //  send), their markers' layout and the exchange
        void takeBodies(demCloud& cloud);


public:

    //- Runtime type information
    ClassName("immersedBoundary");


    // Constructors

        //- Construct from the mesh, reading
        //  constant/immersedBoundaryProperties if present (inactive if not);
        //  otherKeywords are those of the file that others read
        explicit immersedBoundary
        (
            const fvMesh& mesh,
            const wordList& otherKeywords = wordList()
        );

        //- No copy construct
        immersedBoundary(const immersedBoundary&) = delete;

        //- No copy assignment
        void operator=(const immersedBoundary&) = delete;


    // Member Functions

        // Access

            bool active() const
            {
                return active_;
            }

            //- constant/immersedBoundaryProperties (empty if absent)
            const IOdictionary& dict() const
            {
                return dict_;
            }

            const cartesianGrid& grid() const
            {
                return grid_;
            }

            //- Cell label of each index of this processor's box
            const labelList& cellOfBox() const
            {
                return cellOfBox_;
            }

            //- This box's index in direction d of the global cell index i
            //  (periodic directions wrap); -1 beyond a wall or outside the box
            inline label localIndex(const direction d, label i) const
            {
                const label nd = grid_.nCells()[d];
                if (grid_.periodic(d))
                {
                    i = ((i % nd) + nd) % nd;
                }
                const cartesianGrid::box& bx = grid_.localBox();
                const label li = i - bx.start[d];
                return i >= 0 && i < nd && li >= 0 && li < bx.size[d] ? li : -1;
            }

            //- The bodies shared with each processor, in id order (the same
            //  order on both sides)
            const labelListList& shared() const
            {
                return shared_;
            }

            const word& cloudName() const
            {
                return cloudName_;
            }

            const deltaKernel& kernel() const
            {
                return *kernel_;
            }

            //- This step's spheres, and the markers of the last stage
            const DynamicList<body>& bodies() const
            {
                return bodies_;
            }

            const DynamicField<vector>& markers() const
            {
                return X_;
            }

            //- The step's force and torque per owned particle
            const vectorField& force() const
            {
                return force_;
            }

            const vectorField& torque() const
            {
                return torque_;
            }


        // Forcing

            //- Take the cloud: free spheres (any mobile particle without
            //  holdAll or prescribedMotion) move at every stage
            void attach(const demCloud& cloud);

            //- Do the spheres move at every stage?
            bool perStage() const
            {
                return perStage_;
            }

            //- Given motion: take the cloud's spheres for a step of dt
            void beginStep(demCloud& cloud, const scalar dt);

            //- Free spheres: take them at the stage's start
            void beginStage(demCloud& cloud, const scalar dt);

            //- The forcing f of a stage from the predictor u~ (f is set in
            //  the cells the kernels reach, and zeroed where they reached
            //  before)
            void correct
            (
                const vectorField& uTilde,
                vectorField& f,
                const label stage,
                const scalar dt
            );


        // Kernel operations on a field (tests, diagnostics)

            //- Place the markers of the spheres at time tau into the step:
            //  positions, desired velocities, kernel cells (correct() does)
            void placeMarkers(const scalar tau);

            //- Forcing volume of each marker
            const DynamicField<scalar>& markerVolumes() const
            {
                return dV_;
            }

            //- Velocity of u at the markers (of every sphere held here)
            tmp<vectorField> interpolateMarkers(const vectorField& u);

            //- The force density of marker forces F [m/s^2] in this
            //  processor's cells
            tmp<vectorField> spreadMarkers(const vectorField& F) const;


        // Output

            //- The forcing residual and marker count of the step
            void report(Ostream& os) const;

            //- Marker-passes so far (on this processor)
            scalar markerPasses() const
            {
                return markerPasses_;
            }

            //- Wall time per marker-pass by part
            void writeTiming(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
