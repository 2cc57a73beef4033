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
    of f: the field u~ itself is not changed).  The forcing f of all passes goes into
    the momentum step.  The same weights serve interpolation and spreading
    (exact adjoints); kernel cells outside the domain (beyond a wall) are
    left out of both.

    The hydrodynamic force on a sphere is -rhoF sum_l F_l dV_l and its
    torque -rhoF sum_l (X_l - x_c) x F_l dV_l (each stage's forcing enters
    the momentum with the whole dt).

    Spheres with given motion (held fixed: holdAll or the fixed flag, or
    moving with the cloud's prescribedMotion) take their markers once per
    step, at each stage's end time (x_c + u_c tau_k); endStep() hands the
    step's force and torque to the cloud, which moves the spheres once.

    Free spheres (Uhlmann 2005; Kempe & Froehlich 2012, Breugem 2012) move
    at every stage k: beginStage() takes them where the last stage left
    them, correct() forces the fluid towards their velocity, and after the
    stage's projection endStage() adds to the marker force the rate of
    change of the fluid momentum inside each sphere,
        J = rhoF [-dt sum_l F_l dV_l + (int_V(k) u^k - int_V(k-1) u^(k-1)) dV]
    (and the same for the angular momentum about the centre), with the
    integrals over the moving volume: V(k) is the sphere advanced by
    u_c dt_k (over the start's cells at both ends the flux of the diffuse
    surface's fluid through the moving volume was lost: a sphere carried
    at 4 u_g across a grid of D/dx 5 settled 50% slower); within a step a
    stage starts from the last one's end.  Each covers the cells of the
    sphere there, each weighted by its solid
    volume fraction (the sphere's exact chords along x through volumeSamples^2
    rows per cell in y and z; at the default 4 the fractions of a sphere of
    D = 8 h sum to its volume within 0.2%, at 8 within 0.02%).
    The fluid the forcing drags along outside the sphere (its kernels
    reach ~1.2 h beyond the surface) acts like an added mass m_a that the
    explicit coupling sees one stage late: the stage's velocity change is
    multiplied by -m_a/m_p, which is unstable for light spheres (m_p < m_a;
    at D/dx = 8 about rhoP/rhoF < 0.8).  The virtual mass of Schwarz, Kempe
    & Froehlich (2015) adds C = C_v rhoF V to both sides of the particle
    equation, the right side with the velocity change of the last stage
    (Du_old): (m_p + C) Du = J + C Du_old + W dt_k, so that the factor
    becomes (C - m_a)/(m_p + C), stable for C > (m_a - m_p)/2; over a step
    of constant acceleration the lagged term cancels.  The weight and the
    contacts belong in that balance too, but the DEM applies them to m_p
    itself while it substeps the stage's dt_k = 2 alpha_k dt (Kidanemariam
    & Uhlmann 2014).  So the cloud holds the impulse I = (m_p J + C I_old)/
    (m_p + C) over dt_k, I_old the last stage's (the last stage's weight and
    contacts, m_p Du_old - I_old, standing in for this stage's): the same
    factor (C - m_a)/(m_p + C), and a sphere at rest on its contacts feels
    no force from a fluid at rest (with the weight alone in the balance the
    fluid held C/(m_p + C) of it).  The same holds for the spin.  The
    cloud writes the force it holds (externalForce, externalTorque) so that
    a restart continues it.

    innerFluid rigid takes Uhlmann's (2005) approximation instead: the fluid
    inside moves with the sphere, int_V u = V u_c, which turns the mass on
    the left into m_p - rhoF V + C (no integrals: cheaper; without the
    virtual mass it diverged at rhoP/rhoF = 1.5 and D/dx = 8; ratios below
    1.2 are refused).

    write() writes the step's hydrodynamic force and torque (hydroForce,
    hydroTorque): for free spheres the mean over the stages of the force the
    cloud held (its impulse over the step / dt).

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
    volumeSamples 4;        // optional: rows per direction (y, z) of a
                            // cell for the fluid inside free spheres,
                            // [1, 16]; default 4
    virtualMass 1;          // optional: C_v of free spheres, [0, 4];
                            // default 1 (0: none)
    innerFluid  integral;   // optional: integral (default) or rigid
    \endverbatim
    In the solver (forcing.H):
    \verbatim
    immersedBoundary ibm(mesh);
    ibm.attach(cloud);                       // at the start
    // given motion:
    ibm.beginStep(cloud, dt);                // once per step
    ibm.correct(uTilde, fIbm, stage, dt);    // each stage
    ibm.endStep(cloud);                      // force and torque to cloud
    cloud.evolve(dt);
    // free spheres, each stage:
    ibm.beginStage(cloud, U, stage, dt);     // before the stage's forcing
    ibm.correct(uTilde, fIbm, stage, dt);
    ibm.endStage(cloud, U, stage, dt);       // after its projection
    cloud.evolve(2*alpha_k*dt);
    ibm.write(cloud);                        // after cloud.write()
    \endverbatim

SourceFiles
    immersedBoundary.C
    immersedBoundaryForcing.C
    immersedBoundaryExchange.C
    immersedBoundaryInner.C
    immersedBoundaryIO.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "cartesianGrid.H"
#include "deltaKernel.H"
#include "sphereMarkers.H"
#include "demCloud.H"
#include "PtrList.H"
#include "DynamicField.H"
#include "Map.H"
#include "Pair.H"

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

        //- constant/immersedBoundaryProperties (empty if absent)
        IOdictionary dict_;

        bool active_;
        word cloudName_;
        autoPtr<deltaKernel> kernel_;
        label nPasses_;
        scalar retraction_;
        label volumeSamples_;

        //- Virtual mass of free spheres, in units of the fluid they
        //  displace (Schwarz, Kempe & Froehlich 2015)
        scalar virtualMass_;

        //- The fluid inside free spheres moves with them (Uhlmann 2005's
        //  approximation: no integrals; density ratio >= minRigidRatio)
        bool rigidInner_;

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

        // Fluid inside the free spheres (perStage_)

            //- Per body: its first inner cell (and one past the last)
            labelList innerStart_;
            //- The cells a body covers here, their solid volume and its
            //  centroid relative to the body's centre
            DynamicList<label> innerCell_;
            DynamicField<scalar> innerVol_;
            DynamicField<vector> innerR_;
            //- Per body, its partial integrals of u and (x - x_c) x u over
            //  its cells here at the stage's start
            List<vector> innerP0_;
            List<vector> innerL0_;
            //- By body id: those integrals at the last stage's end (over
            //  the volume advanced by U dt_k), the next stage's start
            //  within a step
            Map<Pair<vector>> innerEnd_;

        // Diagnostics

            scalar residualMax_;
            scalar residualRms_;
            label nMarkersOwned_;
            //- Wall time of: placement and exchange of spheres,
            //  interpolation and the exchange of partial sums, spreading;
            //  and of the waits for partial sums (part of the second)
            //  and of the inner integrals and particle forces
            FixedList<scalar, 4> wallTime_;
            scalar waitTime_;
            scalar markerPasses_;


    // Private Member Functions

        //- Read and check the dictionary
        void readDict();

        //- Index of the marker shape of diameter d (made when new)
        label shapeOf(const scalar d);

        //- The range of cells the kernels of a sphere may reach this step
        void supportRange
        (
            const body& b,
            labelVector& lo,
            labelVector& hi
        ) const;

        //- Does a range of cells (periodic directions wrap) meet a box?
        bool meets
        (
            const labelVector& lo,
            const labelVector& hi,
            const cartesianGrid::box& bx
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

        //- The cells each body covers here, with solid volumes, the
        //  bodies advanced by their velocity over the time 'advance'
        void findInnerCells(const scalar advance);

        //- Take the stage's start integrals from the last stage's end
        //  (within a step); false at a step's start: compute them
        bool innerFromLastStage(const label stage);

        //- Each body's partial integrals of u and (x - x_c) x u here
        void innerMoments
        (
            const vectorField& u,
            List<vector>& P,
            List<vector>& L
        ) const;

        //- Complete the shared bodies' P and L with the other processors'
        //  partial sums (in the order of the processors)
        void sumShared(List<vector>& P, List<vector>& L) const;


public:

    //- Runtime type information
    ClassName("immersedBoundary");

    //- Lowest density ratio rhoP/rhoF of free spheres (the inner-fluid
    //  term is measured stable down to it: tests/validation/hardCases)
    static const scalar minDensityRatio;

    //- Lowest density ratio with innerFluid rigid
    static const scalar minRigidRatio;


    // Constructors

        //- Construct from the mesh, reading
        //  constant/immersedBoundaryProperties if present (inactive if not)
        explicit immersedBoundary(const fvMesh& mesh);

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
            //  holdAll or prescribedMotion) move at every stage; their
            //  density ratio must be at least minDensityRatio
            void attach(const demCloud& cloud);

            //- Do the spheres move at every stage?
            bool perStage() const
            {
                return perStage_;
            }

            //- Given motion: take the cloud's spheres for a step of dt
            void beginStep(demCloud& cloud, const scalar dt);

            //- Free spheres: take them at the stage's start, with the fluid
            //  inside them (u = u^(k-1))
            void beginStage
            (
                demCloud& cloud,
                const vectorField& u,
                const label stage,
                const scalar dt
            );

            //- Free spheres: after the stage's projection (u = u^k), the
            //  stage's hydrodynamic force and torque to the cloud (to hold
            //  over its 2 alpha_k dt)
            void endStage
            (
                demCloud& cloud,
                const vectorField& u,
                const label stage,
                const scalar dt
            );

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

            //- Hand the step's force and torque to the cloud
            void endStep(demCloud& cloud) const;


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

            //- Write hydroForce and hydroTorque with the cloud at a write
            //  time (after cloud.write(): the cloud's order)
            void write(const demCloud& cloud) const;

            //- The forcing residual and marker count of the step
            void report(Ostream& os) const;

            //- Wall time per marker-pass by part
            void writeTiming(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
