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

        // Contact partners: the owned particles, then the ghosts

            labelList nbKey_;
            scalarField nbD_;
            boolList nbFixed_;
            vectorField nbX_;
            vectorField nbUh_;
            vectorField nbUp_;
            vectorField nbOmegaP_;
            scalarField nbDampN_;
            scalarField nbDampT_;

            //- Where each other processor's ghosts start
            labelList ghostStart_;

            //- Particles (and periodic images) sent as ghosts to each
            //  processor, this one included
            labelListList sendIdx_;
            List<List<labelVector>> sendImage_;

        // Neighbour lists, valid while no particle moved half the skin

            //- Partners of owned particle i: nbPartners_[nbOffset_[i] ..
            //  nbOffset_[i+1]), sorted by key
            labelList nbOffset_;
            labelList nbPartners_;
            vectorField xBuild_;

        autoPtr<contactModel> contact_;
        autoPtr<linkedCells> cells_;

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

        //- Grid cell (i,j,k) holding a point, clamped into the domain
        labelVector cellIjk(const point& p) const;

        //- Processor whose box holds a point
        label ownerOf(const point& p) const;

        //- Periodic image s (-1, 0, 1 per axis) of particle i
        point image(const label i, const labelVector& s) const;

        //- Send particles to the processors owning their centres
        void migrate();

        //- Choose the ghosts; exchange what they keep until the rebuild
        void selectGhosts();

        //- Refresh the partners' positions and velocities
        void updateGhosts();

        //- Neighbour lists of the owned particles
        void buildLists();

        //- Wrap, migrate, select ghosts, build the lists
        void rebuild();

        //- Has no particle moved more than half the skin since the build?
        bool listsValid() const;

        //- Contact forces and torques at the current positions; dt: the
        //  substep just taken (0: no motion before)
        void contactForces(const scalar dt);

        //- Half kick and drift; predicted velocities
        void kickDrift(const scalar dt);

        //- Second half kick
        void kick(const scalar dt);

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

            //- External force [N] and torque [N m], held over a step
            inline vectorField& fExt();
            inline vectorField& tExt();

            inline scalar mass(const label i) const;
            inline scalar inertia(const label i) const;

            //- Gravity plus buoyancy on particle i [N]
            inline vector weight(const label i) const;


        // Evolution

            //- Substeps for a step of deltaT
            label nSubSteps(const scalar deltaT) const;

            //- Advance by deltaT in nSubSteps(deltaT) substeps
            void evolve(const scalar deltaT);

            //- Advance by deltaT in nSub substeps
            void evolve(const scalar deltaT, const label nSub);

            //- Set all velocities to zero and recompute the contact forces
            void stop();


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

            //- Write the state now into the current time directory
            void writeState() const;

            //- Write the state if this is a write time
            void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demCloudI.H"

#endif

// ************************************************************************* //
