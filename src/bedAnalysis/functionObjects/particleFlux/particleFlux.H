// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::particleFlux

Description
    The volumetric particle flow rate per unit span of a demCloud
    (Kidanemariam & Uhlmann 2014, section 3): its streamwise distribution
    q_p(x) = 1/L_z sum_i u_i A_i(x), with A_i(x) the area of sphere i's
    section at x, averaged over each streamwise column of the grid (the
    sphere's volume in the slab, exact and periodic), and its mean
    <q_p>_x = sum_i V_i u_i/(L_x L_z), with the minimum and maximum over x.
    u_i is the streamwise (x) velocity.  Its wall-normal distribution is the
    flux density <phi_p u_p>_xz(y) = 1/(L_x L_z dy) sum_i u_i V_i(y), V_i(y)
    the sphere's volume in the grid's y-layer (exact), whose integral over y
    is <q_p>_x: it shows how deep into the bed the motion reaches.  The
    solid fraction <phi_p>_xz(y) of the same layers (exact) gives the bed's
    interface from the plane average at any threshold afterwards.

    Like bedInterface it reads the written particle state, so it runs at
    write times (executeControl writeTime) and over written times
    (postProcess).

    Files (postProcessing/<name>/<startTime>/):
    \verbatim
    flux.dat         time <q_p>_x min_x(q_p) max_x(q_p)
    fluxProfile.dat  time q_p at each x column (centres in the header)
    fluxDensity.dat  time <phi_p u_p>_xz at each y layer (centres in the header)
    solidFraction.dat time <phi_p>_xz at each y layer (centres in the header)
    \endverbatim

Usage
    \verbatim
    flux
    {
        type            particleFlux;
        libs            ("libbedAnalysis.so");
        executeControl  writeTime;
        writeControl    writeTime;
        cloud           particles;  // optional, default particles
    }
    \endverbatim

SourceFiles
    particleFlux.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleFlux_H
#define functionObjects_particleFlux_H

#include "bedFunctionObject.H"
#include "cartesianGrid.H"
#include "seriesFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class particleFlux
:
    public bedFunctionObject
{
    // Private data

        const cartesianGrid& grid_;
        autoPtr<seriesFile> meanFile_;
        autoPtr<seriesFile> profileFile_;
        autoPtr<seriesFile> densityFile_;
        autoPtr<seriesFile> fractionFile_;


    // Private Member Functions

        virtual const seriesFile& record() const { return meanFile_(); }
        virtual void analyse();


public:

    //- Runtime type information
    TypeName("particleFlux");


    // Constructors

        particleFlux
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleFlux() = default;


    // Member Functions

        //- Sum of u_x V over the spheres' parts in each slab of the grid
        //  normal to dir (periodic where the grid is)
        static scalarField slabSums
        (
            const cartesianGrid& grid,
            const vectorField& x,
            const scalarField& d,
            const vectorField& U,
            const direction dir
        );

        //- Flux density per y-layer: u_x V in each layer over L_x dy L_z
        static scalarField density
        (
            const cartesianGrid& grid,
            const vectorField& x,
            const scalarField& d,
            const vectorField& U
        );

        //- q_p per x column of the grid: u_x V in each slab over dx L_z
        static scalarField profile
        (
            const cartesianGrid& grid,
            const vectorField& x,
            const scalarField& d,
            const vectorField& U
        );

        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
