// SPDX-License-Identifier: GPL-3.0-or-later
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

    The dashpots are integrated explicitly; where a dense bed would make
    that unstable, a pair's dashpots are limited (demContacts,
    src/dem/README.md).

    The cloud is a facade over parts with one job each:
    - demProperties: the keywords of the dictionary;
    - demDomain: the box, its periodic directions and its walls;
    - demParticles: the owned particles (structure of arrays);
    - demStateFiles: their state in <time>/lagrangian/<cloudName>/;
    - demGhosts: migration to the processors owning the centres, and the
      ghost copies (other processors' particles, periodic images) over
      neighbourExchange, refreshed every substep;
    - demKeyGrid: the key grid and the spatial sort;
    - demNeighbourLists: the neighbour lists (skin a tenth of the largest
      diameter, rebuilt whenever a particle has moved half the skin and
      before the state is written), the candidate pairs of each substep
      and the wall candidates;
    - demContacts: the contact loop over the candidates and the walls,
      instantiated for the law (contactLaw), with the law's vector kernel
      where it has one;
    - demIntegrator: the sums, kicks and drift of velocity Verlet;
    - demStateCheck: the checks of the state where it enters (read or
      created) and after every evolve, each a FatalError naming the
      particles;
    - demDiagnostics: the global sums, the summary of each step and the
      timing.
    Every sum over contacts runs in the order of the keys (demKeyGrid,
    demContacts): serial and parallel runs agree to the last bit.

    The state is read from and written to <time>/lagrangian/<cloudName>/
    (demStateFiles), so that a restart continues exactly.  Without a state
    at the start time the particles come from initialParticles (see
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
    prescribedMotion                // optional: every mobile particle
    {                               // moves and turns at these rates (no
        U       (0.1 0 0);          // forces, no contacts): immersed
        omega   (0 0 0);            // boundaries with given motion
    }
    vectorise       yes;            // optional: the widest vector contact
                                    // kernel of the CPU (yes), or avx512,
                                    // avx2, no (same results with all)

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
    const demParticles& p = dem.particles();  // the state, read only
    dem.externalForce() = ...;      // hydrodynamic force [N] per particle,
    dem.externalTorque() = ...;     // torque [N m], in the order of p.id()
    dem.evolve(runTime.deltaTValue());
    runTime.write();
    dem.write();                    // at write times
    dem.diagnostics().writeTiming(Info);
    \endverbatim

SourceFiles
    demCloud.C
    demCloudI.H
    demCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "cartesianGrid.H"
#include "contactModel.H"
#include "demProperties.H"
#include "demParticles.H"
#include "demStateFiles.H"
#include "demGhosts.H"
#include "demDomain.H"
#include "demKeyGrid.H"
#include "demNeighbourLists.H"
#include "demContacts.H"
#include "demIntegrator.H"
#include "demStateCheck.H"
#include "demDiagnostics.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demCloud
{
public:

    typedef dem::contactState contactState;


private:

    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;
        const word name_;

        //- constant/<cloudName>Properties
        const IOdictionary dict_;

        //- The physics and controls of the dictionary
        const demProperties props_;

        //- Is every particle held fixed?
        bool holdAll_;

        // The parts

            const demDomain domain_;
            demParticles particles_;
            const demStateFiles files_;
            demGhosts ghosts_;
            demKeyGrid keys_;
            demNeighbourLists lists_;
            demContacts contacts_;
            demIntegrator verlet_;
            demStateCheck check_;
            demDiagnostics diagnostics_;

        autoPtr<contactModel> contact_;

        //- Were the contact forces part of the state read?
        bool contactForcesRead_;



    // Private Member Functions

        //- Set the prescribed velocities; with a step, also move the
        //  particles by it (and rebuild the lists when needed)
        void prescribeMotion(const scalar deltaT);

        //- Read the state at the start time; false if there is none
        bool readState();

        //- Create the particles from initialParticles
        void createParticles();

        //- Select the contact model; set the reach of contacts
        void makeContactModel(const scalar dMax);

        //- Wrap, migrate, sort, select ghosts, build the lists
        void rebuild();

        //- The contacts of the substep dt just drifted (0: no motion
        //  before), with diagnose also the diagnostics of the report
        void pairForces(const scalar dt, const bool diagnose);

        //- The integrator's stage; a drift adds to the lists' bound of the
        //  displacements
        void sumForces(const scalar dt, const demIntegrator::stage what);

        //- Contact forces and torques at the current positions, without
        //  motion (dt = 0)
        void contactForces();

        //- Check the state (demStateCheck) and print the summary line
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

            //- Particle and fluid density [kg/m^3]
            inline scalar rhoP() const;
            inline scalar rhoF() const;

            //- Is every particle held fixed (holdAll)?
            inline bool holdAll() const;

            //- Hold every particle fixed, or release them (a solver's
            //  mode; the velocities of held particles are zero)
            void holdAll(const bool hold);

            //- Do the mobile particles move with a given velocity
            //  (prescribedMotion)?
            inline bool prescribed() const;

            //- The owned particles (their state, read only)
            inline const demParticles& particles() const;

            //- External force [N] and torque [N m] on each owned particle
            //  (the hydrodynamic coupling's), in the order of
            //  particles().id(): the cloud's input, the one part of the
            //  particles a caller writes.  Held constant over all substeps
            //  of evolve(), and kept from one evolve() to the next until set
            //  again; zero after construction.  The order changes only
            //  inside evolve() (lists rebuilt: migration, spatial sort),
            //  and the values move with their particles; set the values
            //  after evolve() from particles().id() and particles().x().
            inline vectorField& externalForce();
            inline vectorField& externalTorque();

            //- Zero the time integral of the external force and torque
            //  (demParticles::impulseF())
            void clearExternalImpulse();

            //- The processors near this one and the exchange with them
            inline const neighbourExchange& exchange() const;

            //- Widen the exchange's reach to r from an owned particle's
            //  centre, which may lie up to half the skin outside this
            //  processor's box between rebuilds (collective: the same r
            //  on every processor)
            void requireReach(const scalar r);


        // Evolution

            //- Substeps for a step of deltaT
            label nSubSteps(const scalar deltaT) const;

            //- Advance by deltaT in nSubSteps(deltaT) substeps
            void evolve(const scalar deltaT);

            //- Advance by deltaT in nSub substeps
            void evolve(const scalar deltaT, const label nSub);

            //- Set all velocities to zero and recompute the contact forces
            void stop();


        // Diagnostics

            //- The global sums (energies, contacts), the list builds and
            //  the timing of evolve()
            inline const demDiagnostics& diagnostics() const;


        // Output

            //- Write the state now into the current time directory.  The
            //  lists are rebuilt first (positions wrapped into the domain,
            //  particles on the processors owning their centres; evolve()
            //  rebuilds only when a particle has moved half the skin), so
            //  that the run continues exactly as a restart from this state
            //  does
            void writeState();

            //- Write the state if this is a write time
            void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "demCloudI.H"

#endif

// ************************************************************************* //
