// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    initialParticles: random placement or a text file, checked
\*---------------------------------------------------------------------------*/

#include "initialParticles.H"
#include "checkedInput.H"
#include "linkedCells.H"
#include "Random.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

inline Foam::vector Foam::initialParticles::separation
(
    const point& a,
    const point& b
) const
{
    vector r(b - a);
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            const scalar L = hi_[d] - lo_[d];
            r[d] -= L*std::round(r[d]/L);
        }
    }
    return r;
}


void Foam::initialParticles::setDiameters(const dictionary& coeffs)
{
    const label n =
        checkedInput::get<label>(coeffs, "nParticles", 1, labelMax);
    const scalarList diameters(coeffs.get<scalarList>("diameters"));
    scalarList fractions(diameters.size(), 1.0);
    coeffs.readIfPresent("fractions", fractions);

    if (diameters.empty() || fractions.size() != diameters.size())
    {
        FatalIOErrorInFunction(coeffs)
            << "Keywords 'diameters' and 'fractions' in " << coeffs.name()
            << " need one or more values, as many of each"
            << exit(FatalIOError);
    }
    forAll(diameters, k)
    {
        checkedInput::checkRange<scalar>
        (
            coeffs, "diameters", diameters[k], 0, checkedInput::inf, true
        );
        checkedInput::checkRange<scalar>
        (
            coeffs, "fractions", fractions[k], 0, checkedInput::inf, true
        );
    }

    // Number of each diameter, largest remainders rounded up
    const scalar total = sum(fractions);
    labelList count(diameters.size());
    scalarList rest(diameters.size());
    label assigned = 0;
    forAll(count, k)
    {
        const scalar exact = n*fractions[k]/total;
        count[k] = label(exact);
        rest[k] = exact - count[k];
        assigned += count[k];
    }
    for (; assigned < n; ++assigned)
    {
        const label k = findMax(rest);
        ++count[k];
        rest[k] = -1;
    }

    // Largest first: big spheres are the hard ones to fit
    labelList order;
    sortedOrder(diameters, order);
    d_.setSize(n);
    label i = 0;
    forAllReverse(order, o)
    {
        for (label c = 0; c < count[order[o]]; ++c)
        {
            d_[i++] = diameters[order[o]];
        }
    }
}


void Foam::initialParticles::place
(
    const dictionary& coeffs,
    const scalar range
)
{
    const point boxMin(coeffs.getOrDefault<point>("boxMin", lo_));
    const point boxMax(coeffs.getOrDefault<point>("boxMax", hi_));
    const scalar minGap =
        checkedInput::getOrDefault<scalar>(coeffs, "minGap", range, 0, checkedInput::inf);
    const label seed =
        checkedInput::getOrDefault<label>(coeffs, "seed", 0, 0, labelMax);
    const label maxAttempts =
        checkedInput::getOrDefault<label>(coeffs, "maxAttempts", 10000, 1, labelMax);

    // Centres are drawn from [a, a + span] per direction
    const scalar dMax = max(d_);
    Random rnd(seed);
    linkedCells cells(lo_, hi_, dMax + minGap, periodic_);
    x_.setSize(d_.size());
    fixed_.setSize(d_.size(), false);
    DynamicList<label> near;

    forAll(d_, i)
    {
        const scalar r = 0.5*d_[i];
        vector a, span;
        for (direction k = 0; k < 3; ++k)
        {
            if (periodic_[k] && boxMin[k] <= lo_[k] && boxMax[k] >= hi_[k])
            {
                a[k] = lo_[k];
                span[k] = hi_[k] - lo_[k];
            }
            else
            {
                const scalar wall = periodic_[k] ? 0 : minGap;
                a[k] = max(boxMin[k], lo_[k] + wall) + r;
                span[k] = min(boxMax[k], hi_[k] - wall) - r - a[k];
                if (span[k] < 0)
                {
                    FatalIOErrorInFunction(coeffs)
                        << "The region boxMin " << boxMin << " boxMax "
                        << boxMax << " in " << coeffs.name() << " (within"
                        << " the domain, minGap from walls) is too small"
                        << " for diameter " << d_[i] << exit(FatalIOError);
                }
            }
        }

        bool placed = false;
        for (label attempt = 0; attempt < maxAttempts && !placed; ++attempt)
        {
            point p;
            for (direction k = 0; k < 3; ++k)
            {
                p[k] = a[k] + rnd.sample01<scalar>()*span[k];
                if (p[k] >= hi_[k] && periodic_[k])
                {
                    p[k] = lo_[k];
                }
            }
            near.clear();
            cells.candidates(p, near);
            placed = true;
            for (const label j : near)
            {
                const scalar gap =
                    mag(separation(p, x_[j])) - r - 0.5*d_[j];
                if (gap < minGap)
                {
                    placed = false;
                    break;
                }
            }
            if (placed)
            {
                x_[i] = p;
                cells.insert(i, p);
            }
        }
        if (!placed)
        {
            FatalIOErrorInFunction(coeffs)
                << "Placed only " << i << " of " << d_.size()
                << " particles in the region boxMin " << boxMin << " boxMax "
                << boxMax << " after " << maxAttempts << " attempts for the"
                << " next; enlarge the region or lower nParticles"
                << " (random placement stalls near solid fraction 0.3)"
                << exit(FatalIOError);
        }
    }
}


void Foam::initialParticles::check(const scalar range) const
{
    const scalar dMax = max(d_);
    linkedCells cells(lo_, hi_, dMax, periodic_);
    DynamicList<label> near;

    forAll(x_, i)
    {
        const point& p = x_[i];
        const scalar r = 0.5*d_[i];
        for (direction k = 0; k < 3; ++k)
        {
            if (p[k] < lo_[k] || p[k] > hi_[k])
            {
                FatalErrorInFunction
                    << "Particle with id " << i << " at " << p << " lies outside the"
                    << " domain " << lo_ << " " << hi_ << exit(FatalError);
            }
            if
            (
                !periodic_[k]
             && min(p[k] - lo_[k], hi_[k] - p[k]) - r < -range
            )
            {
                FatalErrorInFunction
                    << "Particle with id " << i << " at " << p << " (diameter "
                    << d_[i] << ") overlaps a wall by more than the force"
                    << " range " << range << exit(FatalError);
            }
        }

        near.clear();
        cells.candidates(p, near);
        for (const label j : near)
        {
            const scalar gap = mag(separation(p, x_[j])) - r - 0.5*d_[j];
            if (gap < -range)
            {
                FatalErrorInFunction
                    << "Particles with ids " << j << " at " << x_[j] << " and " << i
                    << " at " << p << " overlap by " << -gap << ", more than"
                    << " the force range " << range << exit(FatalError);
            }
        }
        cells.insert(i, p);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::initialParticles::initialParticles
(
    const dictionary& dict,
    const cartesianGrid& grid
)
:
    dict_(dict),
    type_(dict.get<word>("type")),
    lo_(grid.origin()),
    hi_(grid.origin() + cmptMultiply(grid.spacing(), vector(grid.nCells())))
{
    checkedInput::checkKeywords
    (
        dict,
        {"type", "fixedBelow", "randomCoeffs", "fileCoeffs"}
    );
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = grid.periodic(d);
    }

    if (type_ != "random" && type_ != "file")
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'type' in " << dict.name() << " is " << type_
            << "; allowed: random, file" << exit(FatalIOError);
    }
    const word coeffsName(type_ + "Coeffs");
    if (!dict.isDict(coeffsName))
    {
        FatalIOErrorInFunction(dict)
            << "Subdictionary '" << coeffsName << "' is missing in "
            << dict.name() << exit(FatalIOError);
    }
    const dictionary& coeffs = dict.subDict(coeffsName);

    if (type_ == "file")
    {
        readFile(coeffs, grid.mesh().time().globalPath());
    }
    else
    {
        checkedInput::checkKeywords
        (
            coeffs,
            {
                "nParticles", "diameters", "fractions", "boxMin", "boxMax",
                "minGap", "seed", "maxAttempts"
            }
        );
        setDiameters(coeffs);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::initialParticles::create(const scalar range)
{
    if (type_ == "random")
    {
        place(dict_.subDict("randomCoeffs"), range);
    }
    check(range);

    if (dict_.found("fixedBelow", keyType::LITERAL))
    {
        const scalar y = dict_.get<scalar>("fixedBelow");
        forAll(x_, i)
        {
            fixed_[i] = fixed_[i] || x_[i].y() < y;
        }
    }
}


// ************************************************************************* //
