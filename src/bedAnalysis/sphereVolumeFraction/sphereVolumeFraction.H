// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::sphereVolumeFraction

Description
    The volume of a sphere in each cell of the uniform grid of a
    cartesianGrid, on this processor's box, periodic images included.

    A cell's volume is the inclusion-exclusion of eight corner values
    C(X, Y, Z): the sphere's volume in {x < X, y < Y, z < Z}.  Along a
    grid line of fixed (Y, Z), C is the integral over x of the area of a
    disc in a quadrant, which has a closed form; the integral is split at
    the grid nodes and where that area changes form, and each piece is
    either a polynomial (disc wholly inside: exact) or integrated by
    12-point Gauss-Legendre after a cosine change of variable (the pieces
    end in (x - x_b)^{3/2} kinks), which gives C to ~1e-8 of the sphere's
    volume.  Since the cells' values telescope, the cells of a sphere sum
    to its volume to round-off, whichever processor or periodic image
    holds them: each processor uses the same node values (the pieces of a
    line are those of the whole sphere).

Usage
    \verbatim
    const sphereVolumeFraction fractions(cartesianGrid::New(mesh));
    scalarField phi(mesh.nCells(), Zero);
    fractions.add(centre, diameter, phi);   // adds the cell fractions
    \endverbatim

SourceFiles
    sphereVolumeFraction.C

\*---------------------------------------------------------------------------*/

#ifndef sphereVolumeFraction_H
#define sphereVolumeFraction_H

#include "cartesianGrid.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphereVolumeFraction
{
    // Private data

        const cartesianGrid& grid_;


    // Private Member Functions

        //- Add one image of the sphere (centre c, radius r)
        scalar addImage(const point& c, scalar r, scalarField& phi) const;


public:

    // Constructors

        explicit sphereVolumeFraction(const cartesianGrid& grid);


    // Member Functions

        //- Area of the disc of radius rho about the origin in {y > a, z > b}
        static scalar quadrantArea(scalar a, scalar b, scalar rho);

        //- Volume of the sphere of radius r about the origin in
        //  {x < X, y < Y, z < Z} at each X of the ascending list Xs
        static void lineVolumes
        (
            const scalarList& Xs,
            scalar Y,
            scalar Z,
            scalar r,
            scalarList& C
        );

        //- Add to phi (one value per local cell) the fraction of each cell
        //  that the sphere and its periodic images fill; return the volume
        //  added on this processor
        scalar add(const point& centre, scalar d, scalarField& phi) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
