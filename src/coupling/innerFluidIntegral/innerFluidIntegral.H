// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::innerFluidIntegral

Description
    The momentum and angular momentum of the fluid inside the free spheres
    of the immersed boundaries, and their change over a stage: the
    integrals of u and (x - x_c) x u over the cells each sphere covers,
    each cell weighted by its solid volume (the sphere's exact chords along
    x through volumeSamples^2 rows per cell in y and z; at the default 4
    the fractions of a sphere of D = 8 h sum to its volume within 0.2%, at
    8 within 0.02%).

    beginStage() takes the integrals at the stage's start: within a step
    the last stage's end, else over the spheres where they are.  change()
    gives the stage's change over the moving volume, the end's integrals
    over each sphere advanced by u_c dt_k (over the start's cells at both
    ends the flux of the diffuse surface's fluid through the moving volume
    is lost: a sphere carried at 4 u_g across a grid of D/dx 5 settled 50%
    slower).  Partial integrals of spheres shared by processors are summed
    in the order of the processors.  particleCoupling turns the change into
    the spheres' impulses.

Usage
    \verbatim
    innerFluidIntegral inner(ibm, volumeSamples);   // volumeSamples [1, 16]
    inner.beginStage(u, stage);             // u = u^(k-1), the bodies here
    List<vector> P, L;
    inner.change(u, dtk, P, L);             // u = u^k, per body of ibm
    \endverbatim

SourceFiles
    innerFluidIntegral.C

\*---------------------------------------------------------------------------*/

#ifndef innerFluidIntegral_H
#define innerFluidIntegral_H

#include "immersedBoundary.H"
#include "Map.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class innerFluidIntegral
{
    // Private data

        //- The forcing of the spheres: their bodies and cells
        const immersedBoundary& ibm_;

        //- Rows per direction of a cell
        const label volumeSamples_;

        //- Grid spacing (cubic cells)
        const scalar h_;

        //- Per body: its first cell (and one past the last)
        labelList start_;

        //- The cells a body covers here, their solid volume and its
        //  centroid relative to the body's centre
        DynamicList<label> cell_;
        DynamicField<scalar> vol_;
        DynamicField<vector> r_;

        //- Per body, its partial integrals of u and (x - x_c) x u over its
        //  cells here at the stage's start
        List<vector> P0_;
        List<vector> L0_;

        //- By body id: those integrals at the last stage's end (over the
        //  volume advanced by U dt_k), the next stage's start within a step
        Map<Pair<vector>> end_;


    // Private Member Functions

        //- The cells each body covers here, with solid volumes, the bodies
        //  advanced by their velocity over the time 'advance'
        void findCells(const scalar advance);

        //- Take the stage's start integrals from the last stage's end
        //  (within a step); false at a step's start: compute them
        bool fromLastStage(const label stage);

        //- Each body's partial integrals of u and (x - x_c) x u here
        void moments
        (
            const vectorField& u,
            List<vector>& P,
            List<vector>& L
        ) const;

        //- Complete the shared bodies' P and L with the other processors'
        //  partial sums (in the order of the processors)
        void sumShared(List<vector>& P, List<vector>& L) const;


public:

    // Constructors

        //- Construct for the spheres of ibm with volumeSamples rows per
        //  direction of a cell
        innerFluidIntegral
        (
            const immersedBoundary& ibm,
            const label volumeSamples
        );

        //- No copy construct
        innerFluidIntegral(const innerFluidIntegral&) = delete;

        //- No copy assignment
        void operator=(const innerFluidIntegral&) = delete;


    // Member Functions

        label volumeSamples() const
        {
            return volumeSamples_;
        }

        //- At the stage's start (u = u^(k-1)): the integrals of the bodies
        //  of ibm
        void beginStage(const vectorField& u, const label stage);

        //- At the stage's end (u = u^k): the change of each body's
        //  integrals over the stage dt_k, summed over the processors
        void change
        (
            const vectorField& u,
            const scalar dtk,
            List<vector>& P,
            List<vector>& L
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
