/*---------------------------------------------------------------------------*\
Class
    Foam::solidPhase

Description
    The solid phase indicator phi_p of a particle state on the grid (the
    exact volume fraction of the spheres in each cell, sphereVolumeFraction;
    where spheres overlap the sum is capped at 1), its spanwise average
    <phi_p>_z(x, y) on every processor, and the bed interface h_b(x) of each
    streamwise column at a threshold of <phi_p>_z (bedProfile).

    The fields phi_p and phi_pz (<phi_p>_z repeated over z) can be written
    at the current time for ParaView.

Usage
    \verbatim
    solidPhase solid(mesh);
    solid.update(particleState(mesh, "particles"), 0.1);
    const scalarField& hb = solid.bedHeight();   // one value per x column
    solid.write();
    \endverbatim

SourceFiles
    solidPhase.C

\*---------------------------------------------------------------------------*/

#ifndef solidPhase_H
#define solidPhase_H

#include "volFields.H"
#include "cartesianGrid.H"
#include "particleState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class solidPhase
{
    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;

        //- phi_p per cell
        volScalarField phi_;

        //- <phi_p>_z per cell
        volScalarField phiZ_;

        //- <phi_p>_z at global (i, j): i + nx j
        scalarField spanwise_;

        //- h_b per global x column
        scalarField bedHeight_;


public:

    // Constructors

        explicit solidPhase(const fvMesh& mesh);


    // Member Functions

        //- Compute phi_p, <phi_p>_z and h_b at the threshold
        void update(const particleState& state, scalar threshold);

        const cartesianGrid& grid() const { return grid_; }
        const volScalarField& phi() const { return phi_; }
        const scalarField& spanwise() const { return spanwise_; }
        const scalarField& bedHeight() const { return bedHeight_; }

        //- Write phi_p and phi_pz at the current time
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
