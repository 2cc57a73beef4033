// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::initialParticles

Description
    The particles a case starts with when no particle state is stored at the
    start time: random non-overlapping placement in a box (reproducible
    from a seed), or the lines "x y z d [fixed]" of a plain text file.
    Every particle is checked: diameter > 0, centre inside the domain, no
    geometric overlap larger than Delta_c with another particle or a wall
    (the walls are the domain bounds in non-periodic directions).

    Every processor builds the same complete list; the cloud keeps the
    particles whose centres lie in its box.

Usage
    In constant/<cloudName>Properties:
    \verbatim
    initialParticles
    {
        type        random;         // random or file
        fixedBelow  0.001;          // optional: particles with centre
                                    // y < fixedBelow [m] are fixed

        randomCoeffs
        {
            nParticles  2000;       // [1, inf)
            diameters   (1e-3 1.2e-3);  // [m], each (0, inf)
            fractions   (0.5 0.5);  // optional number fractions, (0, inf),
                                    // normalised; default equal
            boxMin      (0 0.002 0);    // optional region; default domain
            boxMax      (0.012 0.03 0.012);
            minGap      1e-4;       // optional smallest gap between
                                    // surfaces [m], [0, inf); default
                                    // Delta_c (no initial contacts)
            seed        1;          // [0, inf); same seed, same bed
            maxAttempts 10000;      // optional tries per particle
        }

        fileCoeffs
        {
            file        "constant/particles.dat";   // relative to the case
        }
    }
    \endverbatim
    A file line holds x y z d and optionally 1 for a fixed particle; '#'
    starts a comment.

SourceFiles
    initialParticles.C
    initialParticlesIO.C

\*---------------------------------------------------------------------------*/

#ifndef initialParticles_H
#define initialParticles_H

#include "cartesianGrid.H"
#include "vectorField.H"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class initialParticles
{
    // Private data

        //- The initialParticles dictionary
        const dictionary& dict_;

        //- random or file
        const word type_;

        //- Domain bounds
        const point lo_;
        const point hi_;

        //- Periodic directions (the others end at walls)
        FixedList<bool, 3> periodic_;

        //- Centres, diameters, fixed flags
        vectorField x_;
        scalarField d_;
        boolList fixed_;


    // Private Member Functions

        //- Read the text file's particles
        void readFile(const dictionary& coeffs, const fileName& caseDir);

        //- Assign the random particles' diameters, largest first
        void setDiameters(const dictionary& coeffs);

        //- Place the random particles
        void place(const dictionary& coeffs, const scalar range);

        //- Stop on particles outside the domain or overlapping by > range
        void check(const scalar range) const;

        //- Separation vector from a to b, nearest periodic image
        inline vector separation(const point& a, const point& b) const;


public:

    // Constructors

        //- Read the dictionary; diameters are known after construction
        initialParticles(const dictionary& dict, const cartesianGrid& grid);


    // Member Functions

        //- Diameters
        const scalarField& d() const
        {
            return d_;
        }

        //- Place (random) and check the particles for force range Delta_c
        void create(const scalar range);

        //- Centres (after create)
        const vectorField& x() const
        {
            return x_;
        }

        //- Fixed flags (after create)
        const boolList& fixed() const
        {
            return fixed_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
