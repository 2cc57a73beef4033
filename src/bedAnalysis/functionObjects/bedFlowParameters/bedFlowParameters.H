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
    - u_tau: the plane-averaged total shear stress
      tau(y) = nu d<u>/dy - <u'v'> (per unit density) at the cell faces,
      fitted by a line over fitRange (fractions of <h_f>_x above the bed),
      extrapolated to <h_b>_x, u_tau = sqrt(tau);
    - Re_tau = u_tau <h_f>_x/nu, Theta = u_tau^2/u_g^2,
      Ga = u_g D/nu with u_g = sqrt((rhoP/rhoF - 1)|g| D), and H/D.

    nu is read from constant/transportProperties; rhoP, rhoF and g from
    constant/<cloud>Properties; D is the mean particle diameter unless
    given.  It reads the written particle state, so it runs at write times
    (executeControl writeTime) and over written times (postProcess); U is
    taken from the registry, or read at the time when not there.

    File postProcessing/<name>/<startTime>/flowParameters.dat:
    \verbatim
    time h_b h_f u_b Re_b u_tau Re_tau Theta Ga H/D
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
        fitRange        (0.2 0.8);  // optional, 0 <= lo < hi <= 1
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
