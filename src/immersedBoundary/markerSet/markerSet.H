// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::markerSet

Description
    The markers of the immersed spheres of a stage on this processor: their
    positions X, desired velocities U_d = u_c + omega x r, forcing volumes
    dV, and the cells and weights of their regularized delta kernels
    (deltaKernel), with the two kernel operations of the direct forcing:
    interpolation of a cell field to the markers (the partial sums of
    spheres shared with other processors completed through immersedBodies)
    and spreading of marker forces into the cells as a force density.

    The same weights serve interpolation and spreading, so the two are
    exact adjoints; kernel cells beyond a wall or outside this processor's
    box take no part.  The kernel loops are unrolled for the kernel's width
    and for cells in blockMesh's order (indexed directly) or mapped.

Usage
    \verbatim
    markerSet markers(mesh);
    markers.setKernel(kernel);              // once (active forcing)
    markers.place(bodies, tau);             // bodies at x_c + U tau
    markers.interpolate(u, bodies);         // markers.Ui()
    markers.spread(dF, f);                  // f += the density of dF
    \endverbatim

SourceFiles
    markerSet.C

\*---------------------------------------------------------------------------*/

#ifndef markerSet_H
#define markerSet_H

#include "cartesianGrid.H"
#include "deltaKernel.H"
#include "immersedBodies.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class markerSet
{
public:

    //- Kernel cells of a marker: local box index per direction (already
    //  times the box strides) and weight (zero outside this box or the
    //  domain)
    struct markerKernel
    {
        label idx[3][deltaKernel::maxWidth];
        scalar w[3][deltaKernel::maxWidth];
    };


private:

    // Private data

        const cartesianGrid& grid_;

        //- The kernel (setKernel)
        const deltaKernel* kernel_;

        //- Grid spacing (cubic cells) and 1/h^3
        scalar h_;
        scalar rCellVolume_;

        //- Cell label of each index of this processor's box; is it the
        //  index itself (blockMesh's order)?
        labelList cellOfBox_;
        bool direct_;

        // Markers of the stage (of all bodies, in order)

            DynamicField<vector> X_;
            DynamicField<vector> Ud_;
            DynamicField<scalar> dV_;
            //- The last interpolation
            DynamicField<vector> Ui_;
            DynamicList<markerKernel> kernel3_;

            //- Does the marker's kernel reach a cell of this processor?
            //  (not all of a shared sphere's markers do)
            DynamicList<bool> local_;


    // Private Member Functions

        //- Kernel cells and weights of a point
        void kernelAt(const point& X, markerKernel& k) const;

        //- Interpolate u to the markers begin to end from this
        //  processor's cells (Ui_), for kernels N cells wide, cells in the
        //  box's order or mapped
        template<int N, bool Direct>
        void interpolate
        (
            const vectorField& u,
            const label begin,
            const label end
        );

        //- Add the force density of the marker forces dF to f
        template<int N, bool Direct>
        void spread(const vectorField& dF, vectorField& f) const;


public:

    // Constructors

        //- No markers, no kernel yet
        explicit markerSet(const fvMesh& mesh);

        //- No copy construct
        markerSet(const markerSet&) = delete;

        //- No copy assignment
        void operator=(const markerSet&) = delete;


    // Member Functions

        //- The kernel (kept by reference), and the cells of this
        //  processor's box
        void setKernel(const deltaKernel& kernel);

        //- Cell label of each index of this processor's box
        const labelList& cellOfBox() const
        {
            return cellOfBox_;
        }

        //- This box's index in direction d of the global cell index i
        //  (periodic directions wrap); -1 beyond a wall or outside the box
        inline label localIndex(const direction d, label i) const
        {
            const label nd = grid_.nCells()[d];
            if (grid_.periodic(d))
            {
                i = ((i % nd) + nd) % nd;
            }
            const cartesianGrid::box& bx = grid_.localBox();
            const label li = i - bx.start[d];
            return i >= 0 && i < nd && li >= 0 && li < bx.size[d] ? li : -1;
        }

        //- Place the markers of the bodies at x_c + U tau: positions,
        //  desired velocities, volumes, kernel cells
        void place(const immersedBodies& bodies, const scalar tau);

        label size() const
        {
            return X_.size();
        }

        const DynamicField<vector>& X() const
        {
            return X_;
        }

        const DynamicField<vector>& Ud() const
        {
            return Ud_;
        }

        const DynamicField<scalar>& dV() const
        {
            return dV_;
        }

        //- The last interpolation
        const DynamicField<vector>& Ui() const
        {
            return Ui_;
        }

        DynamicField<vector>& Ui()
        {
            return Ui_;
        }

        //- Interpolate u to the markers (Ui), the shared bodies' partial
        //  sums completed with the other processors'
        void interpolate(const vectorField& u, immersedBodies& bodies);

        //- Add the force density of the marker forces dF to f
        void spread(const vectorField& dF, vectorField& f) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
