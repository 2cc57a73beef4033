// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::drivingForce

Description
    The spatially uniform body force per unit mass (the driving pressure
    gradient, -grad(p)/rho) that drives a periodic channel.

    It enters every Runge-Kutta stage with weight 2 alpha_k; after each
    stage's momentum step correct() may adjust it (constantFlowRate holds
    the bulk velocity).  Each step the step-averaged force and the bulk
    velocity are written to postProcessing/drivingForce/<startTime>/
    drivingForce.dat (a restarted run continues it without duplicate
    times); at write times the current force (gradP) and the step's
    average (gradPStepAverage, as in the series) go to
    <time>/uniform/drivingForceProperties: a restart continues with gradP,
    and bedFlowParameters takes the bed shear stress from the step average.

Usage
    constant/drivingForceProperties:
    \verbatim
    type            constantFlowRate;   // or constantPressureGradient

    constantFlowRateCoeffs
    {
        direction       (1 0 0);        // flow direction (normalised)
        Ubar            0.1;            // bulk velocity to hold [m/s]
    }

    constantPressureGradientCoeffs
    {
        gradP           (1e-3 0 0);     // force per unit mass [m/s^2]
    }
    \endverbatim

SourceFiles
    drivingForce.C
    drivingForceNew.C

\*---------------------------------------------------------------------------*/

#ifndef drivingForce_H
#define drivingForce_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "seriesFile.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class drivingForce
{
protected:

    // Protected data

        const fvMesh& mesh_;

        //- Volume of the domain (the mesh does not move)
        const scalar volume_;

        //- The <type>Coeffs subdictionary
        const dictionary coeffs_;

        //- Force per unit mass now applied
        vector gradP_;

        //- Sum over this step's stages of stage weight times force
        vector stepImpulse_;

        //- Sum of this step's stage time steps
        scalar stepTime_;

        //- postProcessing/drivingForce/<startTime>/drivingForce.dat;
        //  after a restart it writes only times later than the earlier
        //  files hold
        seriesFile file_;


    // Protected Member Functions

        //- Volume average of U over the whole domain
        vector bulkVelocity(const volVectorField& U) const;


public:

    //- Runtime type information
    TypeName("drivingForce");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            drivingForce,
            dictionary,
            (const fvMesh& mesh, const dictionary& dict),
            (mesh, dict)
        );


    // Constructors

        //- Construct from the mesh and constant/drivingForceProperties
        drivingForce(const fvMesh& mesh, const dictionary& dict);

        //- No copy construct
        drivingForce(const drivingForce&) = delete;

        //- No copy assignment
        void operator=(const drivingForce&) = delete;


    // Selectors

        //- Select the type named in constant/drivingForceProperties
        static autoPtr<drivingForce> New(const fvMesh& mesh);


    //- Destructor
    virtual ~drivingForce() = default;


    // Member Functions

        //- Force per unit mass for the coming stage
        const vector& value() const
        {
            return gradP_;
        }

        //- After a stage's momentum step of length stageDt = 2 alpha_k dt:
        //  adjust U and the force as the type requires
        virtual void correct(volVectorField& U, const scalar stageDt);

        //- End of a time step: log and file the step-averaged force and
        //  the bulk velocity; at write times save the state
        void write(const volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
