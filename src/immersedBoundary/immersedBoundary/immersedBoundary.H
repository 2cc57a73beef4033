// SPDX-License-Identifier: GPL-3.0-or-later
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
    reaches its box (immersedBodies: the cloud's owned ones plus those sent
    by their owners once per step) and interpolates from its own cells
    only.  For a sphere shared by several processors the partial sums of
    its markers are added in the order of the processors, so that all have
    the same marker forces, and each spreads into its own cells.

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
    immersedBoundaryIO.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "cartesianGrid.H"
#include "deltaKernel.H"
#include "immersedBodies.H"
#include "markerSet.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary
{
public:

    //- A sphere as the forcing sees it this step
    typedef immersedBodies::body body;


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

        //- Do the spheres move at every stage (free spheres in the cloud)?
        bool perStage_;

        //- Grid spacing (cubic cells)
        scalar h_;

        //- Are the markers placed, and do the spheres stay where they are
        //  (same spheres as at the last placement, all at rest)?
        bool markersPlaced_;
        bool still_;

        //- This step's spheres and the exchange of their partial sums
        immersedBodies bodies_;

        //- Step size of the step
        scalar dt_;

        //- The markers of the stage (of all bodies, in order) and their
        //  kernels
        markerSet markers_;

        //- Force of the stage at the markers [m/s^2]
        DynamicField<vector> F_;

        //- The interpolation of the stage's predictor to the markers
        DynamicField<vector> U0_;

        //- -sum_l F_l dV_l and -sum_l (X_l - x_c) x F_l dV_l of the step
        //  (given motion) or the stage (free spheres), per owned particle
        //  of the cloud
        vectorField force_;
        vectorField torque_;

        // Diagnostics

            scalar residualMax_;
            scalar residualRms_;
            //- The owned sphere of this processor's largest residual: its
            //  residual, id and centre (-1 without one)
            scalar residualLocalMax_;
            label residualId_;
            point residualX_;
            label nMarkersOwned_;
            //- Wall time of: placement and exchange of spheres,
            //  interpolation and the exchange of partial sums, spreading;
            //  and of the waits for partial sums (part of the second)
            FixedList<scalar, 3> wallTime_;
            scalar markerPasses_;


    // Private Member Functions

        //- Read and check the dictionary, which may hold otherKeywords too
        void readDict(const wordList& otherKeywords);

        //- Residual U_d - U~ of the owned bodies' markers (their last
        //  interpolation)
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
                return markers_.cellOfBox();
            }

            //- This box's index in direction d of the global cell index i
            //  (periodic directions wrap); -1 beyond a wall or outside the box
            label localIndex(const direction d, const label i) const
            {
                return markers_.localIndex(d, i);
            }

            //- The bodies shared with each processor, in id order (the same
            //  order on both sides)
            const labelListList& shared() const
            {
                return bodies_.shared();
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
                return bodies_.list();
            }

            const DynamicField<vector>& markers() const
            {
                return markers_.X();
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

            //- Forcing passes per stage
            label nPasses() const
            {
                return nPasses_;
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
                return markers_.dV();
            }

            //- Velocity of u at the markers (of every sphere held here)
            tmp<vectorField> interpolateMarkers(const vectorField& u);

            //- The force density of marker forces F [m/s^2] in this
            //  processor's cells
            tmp<vectorField> spreadMarkers(const vectorField& F) const;


        // Output

            //- The forcing residual and marker count of the step
            void report(Ostream& os) const;

            //- The largest forcing residual |U_d - U| of the step (all
            //  processors)
            scalar residualMax() const
            {
                return residualMax_;
            }

            //- This processor's sphere of the largest residual: its
            //  residual, id (-1 without one) and centre
            scalar residualWorst(label& id, point& x) const
            {
                id = residualId_;
                x = residualX_;
                return residualLocalMax_;
            }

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
