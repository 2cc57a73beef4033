// SPDX-License-Identifier: GPL-3.0-or-later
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

    It is a MeshObject: the function objects of a case share one instance,
    which reads the state and computes once per time, cloud and threshold.

Usage
    \verbatim
    const solidPhase& solid = solidPhase::New(mesh);
    solid.update("particles", 0.1);             // reads the state if needed
    const scalarField& hb = solid.bedHeight();   // one value per x column
    solid.write();
    \endverbatim

SourceFiles
    solidPhase.C

\*---------------------------------------------------------------------------*/

#ifndef solidPhase_H
#define solidPhase_H

#include "MeshObject.H"
#include "volFields.H"
#include "cartesianGrid.H"
#include "particleState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class solidPhase
:
    public MeshObject<fvMesh, TopologicalMeshObject, solidPhase>
{
    // Private data

        const fvMesh& mesh_;
        const cartesianGrid& grid_;

        // The results (a cache, hence mutable) and what they are of

            mutable label timeIndex_;
            mutable scalar time_;
            mutable word cloudName_;
            mutable scalar threshold_;

            mutable autoPtr<particleState> state_;

            //- phi_p per cell
            mutable volScalarField phi_;

            //- <phi_p>_z per cell
            mutable volScalarField phiZ_;

            //- <phi_p>_z at global (i, j): i + nx j
            mutable scalarField spanwise_;

            //- h_b per global x column
            mutable scalarField bedHeight_;


public:

    //- Runtime type information
    TypeName("solidPhase");


    // Constructors

        explicit solidPhase(const fvMesh& mesh);


    //- Destructor
    virtual ~solidPhase() = default;


    // Member Functions

        //- Read the state of cloudName at the current time and compute
        //  phi_p, <phi_p>_z and h_b at the threshold, unless done already
        void update(const word& cloudName, scalar threshold) const;

        const particleState& state() const { return state_(); }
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
