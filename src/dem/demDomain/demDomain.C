// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demDomain: the box, the periodic directions and the walls of a demCloud
\*---------------------------------------------------------------------------*/

#include "demDomain.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::FixedList<bool, 3> Foam::demDomain::periodicDirs(const cartesianGrid& grid)
{
    FixedList<bool, 3> p;
    for (direction d = 0; d < 3; ++d)
    {
        p[d] = grid.periodic(d);
    }
    return p;
}


Foam::labelList Foam::demDomain::walls(const cartesianGrid& grid)
{
    DynamicList<label> walls;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.periodic(d))
        {
            walls.append(d);
        }
    }
    return labelList(walls);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demDomain::demDomain(const cartesianGrid& grid)
:
    lo_(grid.origin()),
    hi_(grid.origin() + cmptMultiply(grid.spacing(), vector(grid.nCells()))),
    periodic_(periodicDirs(grid)),
    wallDirs_(walls(grid))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demDomain::wrap(vectorField& x) const
{
    forAll(x, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                const scalar L = hi_[d] - lo_[d];
                if (x[i][d] >= hi_[d])
                {
                    x[i][d] -= L;
                }
                else if (x[i][d] < lo_[d])
                {
                    x[i][d] += L;
                }
            }
        }
    }
}


// ************************************************************************* //
