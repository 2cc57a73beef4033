// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::particleCoupling

Description
    The particle equation of the spheres of a demCloud in the flow of the
    immersed boundaries (immersedBoundary), and the hand-over of their
    hydrodynamic force and torque to the cloud, which moves them.

    Spheres with given motion (held fixed, or the cloud's
    prescribedMotion): endStep() gives the cloud the step's force and
    torque of the forcing, rhoF times the sum over the stages.

    Free spheres (Uhlmann 2005; Kempe & Froehlich 2012, Breugem 2012) move
    at every stage k: beginStage() takes them where the last stage left
    them (through immersedBoundary::beginStage) with the fluid inside them,
    and after the stage's projection endStage() adds to the marker force
    the rate of change of the fluid momentum inside each sphere,
        J = rhoF [-dt sum_l F_l dV_l + (int_V(k) u^k - int_V(k-1) u^(k-1)) dV]
    (and the same for the angular momentum about the centre), with the
    integrals over the moving volume (innerFluidIntegral): V(k) is the
    sphere advanced by u_c dt_k; within a step a stage starts from the
    last one's end.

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
    no force from a fluid at rest.  The same holds for the spin.  The cloud
    writes the force it holds (externalForce, externalTorque) so that a
    restart continues it.

    innerFluid rigid takes Uhlmann's (2005) approximation instead: the fluid
    inside moves with the sphere, int_V u = V u_c, which turns the mass on
    the left into m_p - rhoF V + C (no integrals: cheaper; without the
    virtual mass it diverged at rhoP/rhoF = 1.5 and D/dx = 8; ratios below
    1.2 are refused).  It belongs to Uhlmann's single-pass forcing: with
    multi-direct forcing (nPasses > 1) the forcing's reaction to a sphere's
    velocity change also carries the fluid inside, which the rigid model
    has taken off the left side already, and a bed at rhoP/rhoF 2.5 and
    D/dx 8 diverged (virtual mass 0 and 1); with nPasses 1 and retraction
    0 it ran (a warning says so at the start).

    write() writes the step's hydrodynamic force and torque (hydroForce,
    hydroTorque): for free spheres the mean over the stages of the force the
    cloud held (its impulse over the step / dt).

Usage
    constant/immersedBoundaryProperties, besides the forcing's keywords
    (immersedBoundary.H):
    \verbatim
    volumeSamples 4;        // optional: rows per direction (y, z) of a
                            // cell for the fluid inside free spheres,
                            // [1, 16]; default 4
    virtualMass 1;          // optional: C_v of free spheres, [0, 4];
                            // default 1 (0: none)
    innerFluid  integral;   // optional: integral (default) or rigid
    \endverbatim
    In the solver:
    \verbatim
    immersedBoundary ibm(mesh, particleCoupling::keywords);
    particleCoupling particleEqn(mesh, ibm);
    particleEqn.attach(cloud);               // at the start
    // given motion, each step:
    ibm.beginStep(cloud, dt);
    ibm.correct(uTilde, fIbm, stage, dt);    // each stage
    particleEqn.endStep(cloud);              // force and torque to cloud
    cloud.evolve(dt);
    // free spheres, each stage:
    particleEqn.beginStage(cloud, U, stage, dt);  // before the forcing
    ibm.correct(uTilde, fIbm, stage, dt);
    particleEqn.endStage(cloud, U, stage, dt);    // after the projection
    cloud.evolve(2*alpha_k*dt);
    particleEqn.write(cloud);                // after cloud.write()
    \endverbatim

SourceFiles
    particleCoupling.C
    particleCouplingIO.C

\*---------------------------------------------------------------------------*/

#ifndef particleCoupling_H
#define particleCoupling_H

#include "innerFluidIntegral.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class particleCoupling
{
    // Private data

        const fvMesh& mesh_;

        //- The forcing of the spheres
        immersedBoundary& ibm_;

        //- Virtual mass of free spheres, in units of the fluid they
        //  displace (Schwarz, Kempe & Froehlich 2015)
        scalar virtualMass_;

        //- The fluid inside free spheres moves with them (Uhlmann 2005's
        //  approximation: no integrals; density ratio >= minRigidRatio)
        bool rigidInner_;

        //- Grid spacing (cubic cells)
        scalar h_;

        //- The fluid inside the free spheres
        innerFluidIntegral inner_;

        //- Wall time of the inner integrals and particle forces
        scalar wallTime_;


public:

    //- Its keywords in constant/immersedBoundaryProperties
    static const wordList keywords;

    //- Lowest density ratio rhoP/rhoF of free spheres (the inner-fluid
    //  term is measured stable down to it: tests/validation/hardCases)
    static const scalar minDensityRatio;

    //- Lowest density ratio with innerFluid rigid
    static const scalar minRigidRatio;


    // Constructors

        //- Construct for the spheres of ibm, reading its dictionary
        particleCoupling(const fvMesh& mesh, immersedBoundary& ibm);

        //- No copy construct
        particleCoupling(const particleCoupling&) = delete;

        //- No copy assignment
        void operator=(const particleCoupling&) = delete;


    // Member Functions

        //- Take the cloud (and attach the forcing to it): free spheres
        //  move at every stage; their density ratio must be at least
        //  minDensityRatio
        void attach(const demCloud& cloud);

        //- Given motion: hand the step's force and torque to the cloud
        void endStep(demCloud& cloud) const;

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

        //- Write hydroForce and hydroTorque with the cloud at a write
        //  time (after cloud.write(): the cloud's order)
        void write(const demCloud& cloud) const;

        //- Wall time per marker-pass of the particle equation
        void writeTiming(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
