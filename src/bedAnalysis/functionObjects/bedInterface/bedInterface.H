// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::bedInterface

Description
    The fluid-bed interface of a demCloud's particles (Kidanemariam &
    Uhlmann 2014, sections 2.4 and 3): the solid phase indicator phi_p
    (exact sphere-cell volume fractions) and its spanwise average
    <phi_p>_z(x, y), the interface h_b(x) where <phi_p>_z = threshold
    (searched from the top down), its streamwise mean, minimum, maximum and
    rms amplitude sqrt(<h_b'^2>_x), the two-point correlation
    R_h(r_x) = <h_b'(x) h_b'(x + r_x)>_x, the mean wavelength lambda_av
    (twice the separation of the global minimum of R_h) and the celerity:
    the shift of the maximum of <h_b'(x, t0) h_b'(x + r_x, t1)>_x, less than
    half the wavelength at t0, over t1 - t0, where t0 is celerityLag
    records before t1.

    The particles are read from the written state (<time>/lagrangian/
    <cloud>/), so it runs at write times (executeControl writeTime) in
    ibmDemFoam or demFoam, and over written times afterwards
    (postProcess, ibmDemFoam -postProcess).  In a run it analyses the
    start time too, unless that time is already recorded.

    Files (postProcessing/<name>/<startTime>/; a restart appends without
    gaps or duplicates, see seriesFile.H):
    \verbatim
    bedHeight.dat    time <h_b>_x min_x(h_b) max_x(h_b) rms lambda_av
    bedProfile.dat   time h_b at each x column (centres in the header)
    correlation.dat  time R_h(r_x), r_x = 0, dx, .. L_x/2
    celerity.dat     time t1-t0 shift celerity
    \endverbatim
    and the fields phi_p and phi_pz (<phi_p>_z) at the analysed times.

Usage
    system/controlDict:
    \verbatim
    libs ("libbedAnalysis.so");
    functions
    {
        bed
        {
            type            bedInterface;
            libs            ("libbedAnalysis.so");
            executeControl  writeTime;
            writeControl    writeTime;
            cloud           particles;  // optional, default particles
            threshold       0.1;        // optional, (0, 1), default 0.1
            celerityLag     1;          // optional, records, default 1
            writeFields     yes;        // optional: phi_p, phi_pz
        }
    }
    \endverbatim

SourceFiles
    bedInterface.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedInterface_H
#define functionObjects_bedInterface_H

#include "bedFunctionObject.H"
#include "solidPhase.H"
#include "seriesFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class bedInterface
:
    public bedFunctionObject
{
    // Private data

        scalar threshold_;
        label celerityLag_;
        bool writeFields_;

        autoPtr<seriesFile> heightFile_;
        autoPtr<seriesFile> profileFile_;
        autoPtr<seriesFile> correlationFile_;
        autoPtr<seriesFile> celerityFile_;

        //- Earlier times and their h_b' profiles (the last celerityLag)
        DynamicList<scalar> times_;
        DynamicList<scalarField> fluctuations_;


    // Private Member Functions

        //- Open the files and take the earlier profiles from bedProfile.dat
        void openFiles();

        virtual const seriesFile& record() const { return heightFile_(); }
        virtual void analyse();


public:

    //- Runtime type information
    TypeName("bedInterface");


    // Constructors

        bedInterface
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bedInterface() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
