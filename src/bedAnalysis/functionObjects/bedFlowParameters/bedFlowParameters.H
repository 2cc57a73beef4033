// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::bedFlowParameters

Description
    The flow parameters of flow over a sediment bed as Kidanemariam &
    Uhlmann (2014, section 2.2) define them, from the fluid velocity and a
    demCloud's written particle state:

    - <h_b>_x: the mean bed height (bedInterface's h_b at the threshold),
      <h_f>_x = L_y - <h_b>_x the mean fluid height (domain top minus bed);
    - u_b = q_f/<h_f>_x, with q_f = int <u>_xz dy over the whole height;
    - Re_b = 2 H u_b/nu, H = <h_f>_x/2 (channel closed) or <h_f>_x (open);
    - the bed shear stress tau_b (per unit density) from the streamwise
      momentum balance of the fluid above the bed, stationary:
      tau_b = gradP <h_f>_x - tau_top, gradP the driving force per unit
      mass (x component) that ibmDemFoam's drivingForce applied over the
      last step (gradPStepAverage in <time>/uniform/drivingForceProperties),
      tau_top = -nu d<u>/dy at the top boundary (the faces with outward
      normal +y, as the solver's viscous flux takes it: a wall's drag, 0 at
      a free-slip top).  In a statistically stationary flow it is the total
      shear stress's fully developed line at <h_b>_x, the u_tau^2 of the paper;
      an instantaneous value differs from the stress there by the
      acceleration of the fluid above the bed, which averages out in time;
    - u_tau = sqrt(tau_b), Re_tau = u_tau <h_f>_x/nu, Theta = tau_b/u_g^2,
      Ga = u_g D/nu with u_g = sqrt((rhoP/rhoF - 1)|g| D), and H/D;
    - tau_fit: the instantaneous plane-averaged total shear stress
      nu d<u>/dy - <u'v'> at the cell faces, fitted by a line over fitRange
      (fractions of <h_f>_x above the bed) and extrapolated to <h_b>_x.  It
      follows the flow's transients (a developing laminar profile); in a
      small turbulent box its profile is not linear and the extrapolation
      can have either sign.

    Nothing is clipped: a tau_b that is not positive (a driving gradient
    against the flow) is written with its sign (u_tau = -sqrt(-tau_b),
    Theta < 0) and warned of; at a time whose drivingForceProperties has no
    gradPStepAverage (the initial fields, or not written by ibmDemFoam)
    gradP, tau_b, u_tau, Re_tau and Theta are nan, with a warning.

    nu is read from constant/transportProperties; rhoP, rhoF and g from
    constant/<cloud>Properties; D is the mean particle diameter unless
    given.  It reads the written particle state, so it runs at write times
    (executeControl writeTime) and over written times (postProcess); U is
    taken from the registry, or read at the time when not there.

    File postProcessing/<name>/<startTime>/flowParameters.dat:
    \verbatim
    time h_b h_f u_b Re_b u_tau Re_tau Theta Ga H/D gradP tau_top tau_b tau_fit
    \endverbatim

Usage
    \verbatim
    flow
    {
        type            bedFlowParameters;
        libs            ("libbedAnalysis.so");
        executeControl  writeTime;
        writeControl    writeTime;
        channel         closed;     // closed (two walls) or open (free slip)
        cloud           particles;  // optional, default particles
        threshold       0.1;        // optional, (0, 1), default 0.1
        fitRange        (0.2 0.8);  // optional, of tau_fit: 0 <= lo < hi <= 1
        D               1e-3;       // optional: the mean diameter
        U               U;          // optional, default U
    }
    \endverbatim

SourceFiles
    bedFlowParameters.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedFlowParameters_H
#define functionObjects_bedFlowParameters_H

#include "bedFunctionObject.H"
#include "solidPhase.H"
#include "seriesFile.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class bedFlowParameters
:
    public bedFunctionObject
{
public:

    enum class channelType { closed, open };

    static const Enum<channelType> channelTypeNames;


private:

    // Private data

        scalar threshold_;
        channelType channel_;
        scalar fitLo_;
        scalar fitHi_;
        scalar D_;
        word UName_;

        //- Kinematic viscosity, densities and gravity of the case
        scalar nu_;
        scalar rhoP_;
        scalar rhoF_;
        vector g_;

        autoPtr<seriesFile> file_;


    // Private Member Functions

        //- Plane averages of u, v and uv per global y layer
        void planeAverages
        (
            const volVectorField& U,
            scalarField& u,
            scalarField& v,
            scalarField& uv
        ) const;

        //- The driving gradient's step average at this time (x component)
        //  from the written drivingForce state; false (warned) if none
        bool drivingGradient(scalar& gradP) const;

        //- The shear stress on the fluid's top boundary, -nu d<u>/dy
        scalar topStress(const volVectorField& U) const;

        virtual const seriesFile& record() const { return file_(); }
        virtual void analyse();


public:

    //- Runtime type information
    TypeName("bedFlowParameters");


    // Constructors

        bedFlowParameters
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bedFlowParameters() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
