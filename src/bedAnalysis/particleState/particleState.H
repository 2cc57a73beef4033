// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::particleState

Description
    The particles of a demCloud at the current time, as written to
    <time>/lagrangian/<cloudName>/ (fields centre, d, U, id; see demCloud.H),
    read by each processor from its own files and gathered on every
    processor in the order of id, so that every sum over them runs in the
    same order in serial and in parallel.

Usage
    \verbatim
    if (particleState::found(mesh, "particles"))
    {
        const particleState state(mesh, "particles");
        forAll(state.d(), i) { ... state.x()[i] ... }
    }
    \endverbatim

SourceFiles
    particleState.C

\*---------------------------------------------------------------------------*/

#ifndef particleState_H
#define particleState_H

#include "fvMesh.H"
#include "vectorField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class particleState
{
    // Private data

        vectorField x_;
        scalarField d_;
        vectorField U_;


public:

    // Constructors

        //- Read the state of cloudName at the mesh's current time; stop
        //  if there is none
        particleState(const fvMesh& mesh, const word& cloudName);


    // Member Functions

        //- Does any processor hold a state of cloudName at the current time?
        static bool found(const fvMesh& mesh, const word& cloudName);

        const vectorField& x() const { return x_; }
        const scalarField& d() const { return d_; }
        const vectorField& U() const { return U_; }
        label size() const { return d_.size(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
