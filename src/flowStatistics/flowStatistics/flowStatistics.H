// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::flowStatistics

Description
    Statistics of a plane channel (streamwise x, wall-normal y, spanwise z):
    averages over the x-z planes of cells (the y-layers of the cartesianGrid,
    summed over processors) and over time from averagingStart on, weighted
    by the time step:

        mean velocity U, V, W and mean pressure p,
        Reynolds stresses <u'u'>, <v'v'>, <w'w'>, <u'v'>, <u'w'>, <v'w'>
        (fluctuations about the time and plane mean),
        total shear stress nu dU/dy - <u'v'>,
        wall shear stress, u_tau and Re_tau = u_tau h/nu.

    The walls are found from U's boundary conditions: a y-boundary that fixes
    the value is a wall, one that does not (slip) is a free-slip surface.
    Closed channel (two walls): h is the half height and u_tau^2 the mean of
    both walls' shear; open channel (wall below, slip above): h is the depth
    and u_tau is the bottom wall's.  The wall shear is the solver's wall
    flux nu U_1/(dy/2) (U_1 the first layer's mean), which the driving
    gradient balances exactly in a statistically steady state.  nu dU/dy at
    a layer is the mean of the two adjacent face gradients.  The total stress
    is the scheme's own momentum flux through the y-faces, nu dU/dy -
    <v_f u_f> (v_f = phi/|S_f|, u_f the linear interpolate; the plane mean of
    v_f is zero), given at a layer as the mean of its two faces: in a
    statistically steady state it lies on tau_w (1 - y/h), up to the
    unsteady remainder of a finite average.

    Outputs:
        postProcessing/<name>/<startTime>/history.dat
            every step: time, instantaneous wall shear stresses, plane-mean
            rms velocities averaged over the height, bulk velocity
        postProcessing/<name>/<time>/profiles.dat
            at each write: the profiles with y+ from the bottom wall; header
            lines give the averaging interval, u_tau and Re_tau
        <time>/uniform/<name>
            at the solver's write times: the running sums, read back on a
            restart so that the averages continue without loss.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        channelStatistics
        {
            type            flowStatistics;
            libs            ("libflowStatistics.so");
            writeControl    writeTime;  // profiles at the solver's writes
            averagingStart  100;        // time the averaging starts
        }
    }
    \endverbatim

    writeControl and averagingStart are required.  writeInterval, timeStart,
    timeEnd, enabled, log and region are accepted as usual; executeControl
    and executeInterval are not, because the averages sample every step.
    Any other keyword stops with a FatalIOError that lists the allowed ones.

SourceFiles
    flowStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_flowStatistics_H
#define functionObjects_flowStatistics_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class flowStatistics
:
    public fvMeshFunctionObject
{
    // Private data

        //- Time from which the averages are taken
        scalar averagingStart_;

        //- Kinematic viscosity (constant/transportProperties)
        scalar nu_;

        //- Walls at the bottom and at the top
        bool bottomWall_, topWall_;

        //- Number of y-layers, their spacing and the bottom wall's y
        label ny_;
        scalar dy_, y0_;

        //- Cells per layer (global)
        label nPlane_;

        //- Averaging time (sum of time steps) and number of samples
        scalar avgTime_;
        label nSamples_;

        //- Time-step weighted sums of the plane means of U, U U and p
        vectorField sumU_;
        symmTensorField sumUU_;
        scalarField sumP_;

        //- Time-step weighted sums of the plane means of v_f u_f at the
        //  ny + 1 y-faces
        scalarField sumVU_;

        //- Time index last sampled and last written: the solver may call
        //  the function objects more than once per step
        label executedIndex_, writtenIndex_;

        //- Per-step history (master only)
        autoPtr<OFstream> history_;


    // Private Member Functions

        //- Find the walls from U's boundary conditions
        void findWalls(const dictionary& dict);

        //- Plane means of U, U U and p of each layer and of v_f u_f at
        //  each y-face (all processors)
        void planeMeans
        (
            vectorField& U,
            symmTensorField& UU,
            scalarField& p,
            scalarField& VU
        ) const;

        //- Wall shear stresses (bottom, top) of a mean profile
        Pair<scalar> wallShear(const vectorField& U) const;

        //- Half height (closed) or depth (open)
        scalar h() const;

        //- The running sums' file in the current time's uniform folder
        IOobject stateObject(IOobject::readOption r) const;

        //- Read the running sums written at the start time, if any
        void readState();

        //- Write the running sums into <time>/uniform/<name>
        void writeState() const;

        //- Append a line to history.dat
        void writeHistory
        (
            const vectorField& U,
            const symmTensorField& UU
        );

        //- No copy construct
        flowStatistics(const flowStatistics&) = delete;

        //- No copy assignment
        void operator=(const flowStatistics&) = delete;


public:

    //- Runtime type information
    TypeName("flowStatistics");


    // Constructors

        //- Construct from Time and dictionary
        flowStatistics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~flowStatistics() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Sample the current fields
        virtual bool execute();

        //- Write the profiles
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
