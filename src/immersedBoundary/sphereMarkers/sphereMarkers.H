// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::sphereMarkers

Description
    The Lagrangian markers of a sphere of radius R on a grid of spacing h
    (Uhlmann 2005): N = round((pi/3)(12 (R/h)^2 + 1)) points spread evenly
    over the surface (a Fibonacci lattice: equal areas, spacing close to h),
    each with the forcing volume dV = (pi h/(3 N))(12 R^2 + h^2), so that
    the volumes add up to the shell of thickness h around the surface.

    R is the radius of the marker sphere: the particle radius, or with the
    retraction of Breugem (2012) the radius minus r_d h.

Usage
    \verbatim
    sphereMarkers m(R, h);
    forAll(m.unit(), l) { const point X = centre + m.radius()*m.unit()[l]; }
    \endverbatim

SourceFiles
    sphereMarkers.C

\*---------------------------------------------------------------------------*/

#ifndef sphereMarkers_H
#define sphereMarkers_H

#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphereMarkers
{
    // Private data

        scalar radius_;

        //- Unit vectors from the centre to the markers
        vectorField unit_;

        //- Forcing volume of each marker
        scalar dV_;


public:

    // Constructors

        //- Markers of the sphere of radius R on a grid of spacing h
        sphereMarkers(const scalar R, const scalar h);


    // Member Functions

        //- Number of markers for a sphere of radius R at spacing h
        static label count(const scalar R, const scalar h);

        scalar radius() const
        {
            return radius_;
        }

        const vectorField& unit() const
        {
            return unit_;
        }

        label size() const
        {
            return unit_.size();
        }

        scalar dV() const
        {
            return dV_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
