/*---------------------------------------------------------------------------*\
Class
    Foam::demCloud

Description
    Soft-sphere DEM of spheres (one or several diameters, one density) on
    the domain of the cartesianGrid layer: translation and rotation under
    gravity (submerged weight when buoyancy is on), contacts with each
    other and with the walls (the domain bounds in non-periodic
    directions) through a contactModel, periodic in the periodic
    directions, and a per-particle external force and torque (the
    hydrodynamic coupling sets them) held constant over a step.

    evolve(deltaT) advances one (fluid) step in N substeps of velocity
    Verlet: half kick, drift, contact forces at the new positions with the
    velocities predicted to the substep's end, half kick.  N is given, or
    derived so that the shortest contact (two of the smallest particles)
    spans at least substepsPerContact substeps.

    The dashpots are integrated explicitly, which is stable while a
    particle's summed damping rate times the substep stays below one.  In a
    dense bed with c_t = c_n and ~10 substeps per contact it does not: a
    pair's normal and tangential dashpots are then scaled by
    0.9/(dt (rate_i + rate_j)), with rate_i the sum over particle i's
    contacts at the previous substep of c_n/m_i (normal) or 3.5 c_t/m_i
    (tangential, rotation included).  Resolved contacts (a binary
    collision at >= 10 substeps) are not affected.

    The state is a structure of arrays.  Each processor owns the particles
    whose centres lie in its box of the grid and holds ghost copies of the
    particles within reach of its box: other processors' particles and
    periodic images.  Contacts are found through neighbour lists (linked
    cells of size >= largest diameter + Delta_c + skin, skin = a tenth of
    the largest diameter), rebuilt at the end of every step and whenever a
    particle has moved half the skin; a rebuild wraps positions into the
    domain, migrates particles to their new owner and chooses the ghosts,
    which are refreshed at every substep.  The force on a particle sums its
    contacts in the order of the partners' ids, so serial and parallel runs
    agree to the last bit.

    The state is read from and written to <time>/lagrangian/<cloudName>/
    as an OpenFOAM cloud (positions and coordinates for ParaView and
    foamToVTK) with the fields centre (exact centres; a restart reads
    these), d, U, omega, fixed (0/1), id, and contactForce, contactTorque,
    normalDampingRate and tangentialDampingRate (the substep's carry-over),
    so that a restart continues exactly.  Without a state at the start
    time the particles come from initialParticles (see
    initialParticles.H).

Usage
    constant/<cloudName>Properties (cloudName default: particles):
    \verbatim
    rhoP            2500;           // particle density [kg/m^3], (0, inf)
    rhoF            1000;           // fluid density [kg/m^3], [0, inf)
    g               (0 -9.81 0);    // gravity [m/s^2]
    buoyancy        yes;            // weight (rhoP - rhoF) V g; no: rhoP V g
    nSubSteps       auto;           // substeps per step: auto or [1, inf)
    substepsPerContact 10;          // with auto: [1, inf), default 10
    holdAll         no;             // optional: hold every particle fixed

    contactModel    linearSpringDashpot;
    linearSpringDashpotCoeffs
    {
        forceRange  1e-4;           // Delta_c [m]; default one grid spacing
        knByWeight  17000;          // or kn [N/m]
        epsD        0.3;            // or cn [kg/s]
        muC         0.4;
    }

    initialParticles                // used when the start time has no state
    {
        type        random;         // or file
        fixedBelow  0.001;          // optional
        randomCoeffs
        {
            nParticles  2000;
            diameters   (1e-3);
            boxMin      (0 0.001 0);
            boxMax      (0.012 0.03 0.012);
            seed        1;
        }
        fileCoeffs { file "constant/particles.dat"; }
    }

    settle                          // read by demFoam only
    {
        kineticEnergyRatio  1e-4;
    }
    \endverbatim
    In a solver:
    \verbatim
    demCloud dem(mesh);             // or demCloud dem(mesh, "beads")
    dem.fExt() = ...;               // hydrodynamic force [N] per particle
    dem.evolve(runTime.deltaTValue());
    runTime.write();
    dem.write();                    // at write times
    \endverbatim

SourceFiles
    demCloud.C
    demCloudI.H
    demCloudContacts.C
    demCloudExchange.C
    demCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "cartesianGrid.H"
#include "contactModel.H"
#include "linkedCells.H"
#include "vectorField.H"
#include "scalarField.H"
#include "boolList.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demCloud
{
    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;
        const word name_;

        //- constant/<cloudName>Properties
        const IOdictionary dict_;

        // Physics

            scalar rhoP_;
            scalar rhoF_;
            vector g_;
            bool buoyancy_;
            bool holdAll_;

            //- Substeps per step; 0: derived from the contact duration
            label nSubSteps_;
            scalar substepsPerContact_;

        // Geometry

            point lo_;
            point hi_;
            FixedList<bool, 3> periodic_;

            //- The non-periodic directions (walls at lo and hi)
            labelList wallDirs_;

            //- Every processor's box
            List<point> boxLo_;
            List<point> boxHi_;

            //- Margin of the neighbour lists: a tenth of the largest diameter
            scalar skin_;

            //- Reach of ghosts and size of the linked cells: largest
            //  diameter + Delta_c + skin
            scalar cutoff_;

        // Owned particles (structure of arrays)

            labelList id_;
            scalarField d_;
            vectorField x_;
            //- Velocity; the half-step velocity within a substep
            vectorField U_;
            vectorField omega_;
            boolList fixed_;
            vectorField fExt_;
            vectorField tExt_;
            vectorField fc_;
            vectorField tc_;
            //- Sum over the last contacts of c_n/m and of 3.5 c_t/m [1/s]
            scalarField dampN_;
            scalarField dampT_;
            //- Velocities predicted to the end of the substep
            vectorField Up_;
            vectorField omegaP_;

            // Derived from d, fixed and id (setDerived)

                scalarField radius_;
                scalarField mass_;
                //- 1/m and 1/I; zero for fixed particles
                scalarField invMass_;
                scalarField invInertia_;
                vectorField weight_;
                //- Sort key (imageKey of id, no image)
                labelList key_;

            //- External force plus weight, set at the start of evolve()
            vectorField fConst_;

            //- Is every external torque zero (set with fConst_)?
            bool tExtZero_;

            //- The substep of the current evolve() (0 before any)
            scalar dt_;

        // Ghosts: other processors' particles and periodic images

            // Fixed until the next rebuild

                DynamicList<label> gKey_;
                DynamicField<scalar> gRadius_;
                DynamicField<scalar> gMass_;
                DynamicList<bool> gFixed_;

            // Refreshed every substep

                DynamicField<vector> gX_;
                DynamicField<vector> gUh_;
                DynamicField<vector> gUp_;
                DynamicField<vector> gOmegaP_;
                DynamicField<scalar> gDampN_;
                DynamicField<scalar> gDampT_;

            //- Where each processor's ghosts start (this processor's own
            //  periodic images at its own place); size nProcs + 1
            labelList ghostStart_;

            //- Particles (and periodic images) sent as ghosts to each
            //  processor, this one included
            labelListList sendIdx_;
            List<List<labelVector>> sendImage_;

        // Neighbour lists, valid while no particle moved half the skin

            //- Pairs of owned particles, each once: the partners j > i of
            //  owned particle i are pairJ_[pairStart_[i] .. pairStart_[i+1]);
            //  pairI_ the i of each pair, pairLim2_ its squared reach of
            //  contact (r_i + r_j + Delta_c)^2 with a margin of round-off
            labelList pairStart_;
            DynamicList<label> pairI_;
            DynamicList<label> pairJ_;
            DynamicField<scalar> pairLim2_;

            //- Each pair's slot in the row of i and in the row of j (-1: a
            //  fixed end, which has no row)
            DynamicList<label> pairSlotI_;
            DynamicList<label> pairSlotJ_;

            //- Each pair's effective mass
            DynamicField<scalar> pairMEff_;

            //- Ghost partners of owned mobile particle i:
            //  ghostPairG_[ghostPairStart_[i] .. ghostPairStart_[i+1])
            labelList ghostPairStart_;
            DynamicList<label> ghostPairI_;
            DynamicList<label> ghostPairG_;
            DynamicField<scalar> ghostPairLim2_;
            DynamicField<scalar> ghostPairMEff_;
            DynamicList<label> ghostPairSlot_;

            //- The pairs within reach of contact now or at the substep's
            //  start (contactForces)
            DynamicList<label> candidates_;

            //- Rows: the slots of owned particle i's partners, in the order
            //  of the partners' keys, are rowStart_[i] .. rowStart_[i+1]
            labelList rowStart_;

            //- Per slot: the contact end holding this substep's force,
            //  torque and damping rates on the row's particle; 0 (an end
            //  of zeros) when the pair is not in contact
            DynamicList<label> slotEnd_;

            //- The slots set this substep (reset at the next)
            DynamicList<label> usedSlots_;

            //- Contact ends of this substep: end 0 is zero, then nEnd_ - 1
            //  ends written by the contacts in contact
            DynamicField<vector> endF_;
            DynamicField<vector> endT_;
            DynamicField<scalar> endRateN_;
            DynamicField<scalar> endRateT_;
            label nEnd_;

            //- Mobile particles in reach of a wall now or at the substep's
            //  start (found at the drift), in storage order
            DynamicList<label> wallCandidates_;

            //- Wall contacts of this substep in storage order of their
            //  particles and per particle in the order of the walls: the
            //  particle, force, torque and damping rates
            DynamicList<label> wallP_;
            DynamicField<vector> wallF_;
            DynamicField<vector> wallT_;
            DynamicField<scalar> wallRateN_;
            DynamicField<scalar> wallRateT_;

            //- Rebuild scratch (kept, so that rebuilds do not allocate):
            //  row keys and references, fill positions, sort order, and
            //  one buffer per type for reordering
            DynamicList<label> rowKey_;
            DynamicList<label> rowRef_;
            labelList rowFill_;
            labelList order_;
            List<vector> scratchV_;
            List<scalar> scratchS_;
            List<label> scratchL_;
            List<bool> scratchB_;

            //- Positions at the build, and the largest squared displacement
            //  since then (after the last drift)
            vectorField xBuild_;
            scalar maxMove2_;

            //- Rebuilds so far (diagnostics)
            label nRebuilds_;

        autoPtr<contactModel> contact_;
        autoPtr<linkedCells> cells_;

        // Contacts evaluated together

            contactBatch batch_;

            //- Per batch entry: slots of the two ends (-1: none), radii,
            //  masses and share of the contact count; for walls the
            //  particle in slotI
            labelList bSlotI_;
            labelList bSlotJ_;
            scalarField bRadiusI_;
            scalarField bRadiusJ_;
            scalarField bInvMassI_;
            scalarField bInvMassJ_;
            labelList bParticle_;
            scalarField bShare_;

        //- Were the contact forces part of the state read?
        bool contactForcesRead_;

        // Diagnostics of the last contact evaluation (this processor)

            scalar nContacts_;
            scalar maxOverlap_;
            scalar elasticEnergy_;


    // Private Member Functions

        //- Read the physics keywords
        void readDict();

        //- Read the state at the start time; false if there is none
        bool readState();

        //- Create the particles from initialParticles
        void createParticles();

        //- Select the contact model; set the reach of contacts
        void makeContactModel(const scalar dMax);

        //- Keep the particles listed (in this order)
        void subset(const labelUList& keep);

        //- Radius, mass, inverse mass and inertia, weight and key
        void setDerived();

        //- Grid cell (i,j,k) holding a point, clamped into the domain
        labelVector cellIjk(const point& p) const;

        //- Processor whose box holds a point
        label ownerOf(const point& p) const;

        //- Periodic image s (-1, 0, 1 per axis) of particle i
        point image(const label i, const labelVector& s) const;

        //- Send particles to the processors owning their centres
        void migrate();

        //- Order the owned particles by linked cell, then by id
        void sortSpatially();

        //- Choose the ghosts; exchange what they keep until the rebuild
        void selectGhosts();

        //- Refresh the ghosts' positions, velocities and damping rates
        void updateGhosts();

        //- Neighbour lists of the owned particles
        void buildLists();

        //- Wrap, migrate, sort, select ghosts, build the lists
        void rebuild();

        //- Has no particle moved more than half the skin since the build?
        bool listsValid() const;

        //- Contact forces and torques at the current positions, without
        //  motion (dt = 0)
        void contactForces();

        //- The contacts of the substep dt just drifted (0: no motion
        //  before): their forces, torques and damping rates in the slots
        //  and wall lists
        void pairForces(const scalar dt);

        //- Evaluate the batch of pair contacts; write their ends and slots
        void flushPairs();

        //- Evaluate the batch of wall contacts; append them to wallP_ etc.
        void flushWalls();

        //- Sum each particle's contacts into fc_, tc_, dampN_, dampT_;
        //  then with nKick 1 the second half kick, with nKick 2 also the
        //  next substep's first half kick and drift (the same forces)
        void sumForces(const scalar dt, const label nKick);

        //- Half kick and drift of particle i (kick twice: the last
        //  substep's second half first); predicted velocities, largest
        //  displacement, wall candidates
        inline void kickDrift
        (
            const label i,
            const scalar dt,
            const bool twice,
            scalar& maxMove2
        );

        //- Half kick and drift of all particles (the first of a step)
        void kickDrift(const scalar dt);

        //- Is particle i in reach of a wall now or at the substep's start?
        inline bool nearWall(const label i, const scalar dt) const;

        //- Find the wall candidates
        void findWallCandidates(const scalar dt);

        //- fConst_ and tExtZero_ from the external forces and torques
        void setExternal();

        //- Print the state summary line
        void report(const label nSub) const;


public:

    //- Runtime type information
    ClassName("demCloud");


    // Constructors

        //- Construct from the mesh, reading constant/<cloudName>Properties
        //  and the state at the start time (or creating the particles)
        demCloud(const fvMesh& mesh, const word& cloudName = "particles");

        //- No copy construct
        demCloud(const demCloud&) = delete;

        //- No copy assignment
        void operator=(const demCloud&) = delete;


    // Member Functions

        // Access

            inline const word& name() const;
            inline const dictionary& dict() const;
            inline const contactModel& contact() const;

            //- Owned particles
            inline label size() const;
            inline const labelList& id() const;
            inline const scalarField& d() const;
            inline const vectorField& x() const;
            inline const vectorField& U() const;
            inline const vectorField& omega() const;
            inline const boolList& fixed() const;

            //- External force [N] on each owned particle (the hydrodynamic
            //  force of a coupled solver), one value per owned particle in
            //  the order of id().  Held constant over all substeps of
            //  evolve(), and kept from one evolve() to the next until set
            //  again; zero after construction (not part of the state
            //  written).  The order changes only inside evolve() (lists
            //  rebuilt: migration, spatial sort), and the values move with
            //  their particles; set the values after evolve() from id()
            //  and x().
            inline vectorField& externalForce();
            inline const vectorField& externalForce() const;

            //- External torque [N m] on each owned particle, like
            //  externalForce()
            inline vectorField& externalTorque();
            inline const vectorField& externalTorque() const;

            //- Short names of externalForce() and externalTorque()
            inline vectorField& fExt();
            inline vectorField& tExt();

            inline scalar mass(const label i) const;
            inline scalar inertia(const label i) const;

            //- Gravity plus buoyancy on particle i [N]
            inline vector weight(const label i) const;

            //- Neighbour-list builds so far (construction included)
            inline label nRebuilds() const;


        // Evolution

            //- Substeps for a step of deltaT
            label nSubSteps(const scalar deltaT) const;

            //- Advance by deltaT in nSubSteps(deltaT) substeps
            void evolve(const scalar deltaT);

            //- Advance by deltaT in nSub substeps
            void evolve(const scalar deltaT, const label nSub);

            //- Set all velocities to zero and recompute the contact forces
            void stop();

            //- Rebuild now: wrap the positions into the domain, move the
            //  particles to the processors owning their centres, choose the
            //  ghosts, sort and build the neighbour lists.  evolve()
            //  rebuilds only when a particle has moved half the skin, so
            //  in between a centre may lie up to half the skin outside the
            //  domain or its processor's box.
            void refresh();


        // Global diagnostics

            label nParticles() const;
            scalar kineticEnergy() const;

            //- Gravitational potential energy -sum(weight . x) (meaningful
            //  when gravity has no periodic component)
            scalar potentialEnergy() const;
            scalar elasticEnergy() const;

            //- Largest penetration Delta_c - gap over all contacts
            scalar maxOverlap() const;

            //- Sum over mobile particles of net weight times diameter
            scalar weightTimesDiameter() const;


        // Output

            //- Write the state now into the current time directory.  The
            //  lists are rebuilt first (positions wrapped into the domain,
            //  particles on the processors owning their centres), so that
            //  the run continues exactly as a restart from this state does
            void writeState();

            //- Write the state if this is a write time
            void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demCloudI.H"

#endif

// ************************************************************************* //
