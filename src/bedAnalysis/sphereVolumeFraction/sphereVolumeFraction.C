// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    sphereVolumeFraction: sphere-cell volumes on the uniform grid
\*---------------------------------------------------------------------------*/

#include "sphereVolumeFraction.H"
#include "mathematicalConstants.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Positive half of the 12-point Gauss-Legendre rule on [-1, 1]
    const scalar gauss[6][2] =
    {
        {0.12523340851146891, 0.24914704581340269},
        {0.36783149899818018, 0.23349253653835464},
        {0.58731795428661748, 0.20316742672306565},
        {0.76990267419430469, 0.16007832854334611},
        {0.9041172563704748, 0.10693932599531888},
        {0.98156063424671924, 0.047175336386512022}
    };

    //- Area of the disc in {z > b}
    scalar segmentArea(const scalar b, const scalar rho)
    {
        if (b >= rho)
        {
            return 0;
        }
        if (b <= -rho)
        {
            return constant::mathematical::pi*rho*rho;
        }
        return rho*rho*std::acos(b/rho) - b*std::sqrt(rho*rho - b*b);
    }

    //- Antiderivative of sqrt(rho^2 - y^2)
    scalar chordIntegral(const scalar y, const scalar rho)
    {
        const scalar s = std::min(scalar(1), std::max(scalar(-1), y/rho));
        return 0.5*(y*std::sqrt(std::max(rho*rho - y*y, scalar(0)))
          + rho*rho*std::asin(s));
    }

    //- The rule mapped by x = (1 - cos(pi t))/2, t in [0, 1]: the nodes in
    //  [0, 1] and their weights, dx/dt included
    struct mappedRule
    {
        scalar x[12];
        scalar w[12];

        mappedRule()
        {
            const scalar pi = constant::mathematical::pi;
            for (label k = 0; k < 12; ++k)
            {
                const scalar s = k < 6 ? -gauss[k][0] : gauss[k - 6][0];
                const scalar t = 0.5*(1 + s);
                x[k] = 0.5*(1 - std::cos(pi*t));
                w[k] = 0.5*gauss[k % 6][1]*0.5*pi*std::sin(pi*t);
            }
        }
    };

    const mappedRule rule;

    //- Integral of pi (r^2 - x^2) from a to b: a disc wholly inside
    scalar fullDiscs(const scalar a, const scalar b, const scalar r)
    {
        return constant::mathematical::pi
           *(r*r*(b - a) - (b*b*b - a*a*a)/3);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphereVolumeFraction::sphereVolumeFraction(const cartesianGrid& grid)
:
    grid_(grid)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphereVolumeFraction::quadrantArea
(
    const scalar a,
    const scalar b,
    const scalar rho
)
{
    if (rho <= 0)
    {
        return 0;
    }
    if (a < 0)
    {
        return segmentArea(b, rho) - quadrantArea(-a, b, rho);
    }
    if (b < 0)
    {
        return segmentArea(a, rho) - quadrantArea(a, -b, rho);
    }
    if (a*a + b*b >= rho*rho)
    {
        return 0;
    }
    const scalar y1 = std::sqrt(rho*rho - b*b);
    return chordIntegral(y1, rho) - chordIntegral(a, rho) - b*(y1 - a);
}


void Foam::sphereVolumeFraction::lineVolumes
(
    const scalarList& Xs,
    const scalar Y,
    const scalar Z,
    const scalar r,
    scalarList& C
)
{
    C.setSize(Xs.size());
    C = Zero;
    if (Y <= -r || Z <= -r)
    {
        return;
    }

    // Ends of the pieces: the sphere's ends, the nodes inside it and where
    // the disc's area in the quadrant changes form
    DynamicList<scalar> ends(Xs.size() + 8);
    ends.append(-r);
    ends.append(r);
    for (const scalar X : Xs)
    {
        if (X > -r && X < r)
        {
            ends.append(X);
        }
    }
    const scalar kinks[3] = {mag(Y), mag(Z), std::sqrt(Y*Y + Z*Z)};
    for (const scalar rb : kinks)
    {
        if (rb < r)
        {
            const scalar xb = std::sqrt(r*r - rb*rb);
            ends.append(-xb);
            ends.append(xb);
        }
    }
    std::sort(ends.begin(), ends.end());

    // Cumulative volume at each end; a node's value is that of its end
    scalarList cum(ends.size(), Zero);
    for (label p = 1; p < ends.size(); ++p)
    {
        const scalar a = ends[p - 1];
        const scalar b = ends[p];
        scalar v = 0;
        if (b > a)
        {
            const scalar xm = 0.5*(a + b);
            const scalar rhoM = std::sqrt(std::max(r*r - xm*xm, scalar(0)));
            if (Y >= rhoM && Z >= rhoM)
            {
                v = fullDiscs(a, b, r);
            }
            else if (quadrantArea(-Y, -Z, rhoM) > 0)
            {
                for (label k = 0; k < 12; ++k)
                {
                    const scalar x = a + (b - a)*rule.x[k];
                    const scalar rho =
                        std::sqrt(std::max(r*r - x*x, scalar(0)));
                    v += (b - a)*rule.w[k]*quadrantArea(-Y, -Z, rho);
                }
            }
        }
        cum[p] = cum[p - 1] + v;
    }

    forAll(Xs, i)
    {
        if (Xs[i] >= r)
        {
            C[i] = cum.last();
        }
        else if (Xs[i] > -r)
        {
            C[i] = cum[std::lower_bound(ends.begin(), ends.end(), Xs[i])
              - ends.begin()];
        }
    }
}


Foam::scalar Foam::sphereVolumeFraction::addImage
(
    const point& c,
    const scalar r,
    scalarField& phi
) const
{
    const point& o = grid_.origin();
    const vector& h = grid_.spacing();
    const labelVector& n = grid_.nCells();
    const cartesianGrid::box& b = grid_.localBox();

    // The sphere's cells (global), and those of them on this processor
    labelVector s0, s1, l0, l1;
    for (direction d = 0; d < 3; ++d)
    {
        s0[d] = label(std::floor((c[d] - r - o[d])/h[d]));
        s1[d] = label(std::floor((c[d] + r - o[d])/h[d]));
        l0[d] = std::max(s0[d], std::max(b.start[d], label(0)));
        l1[d] = std::min
        (
            s1[d], std::min(b.start[d] + b.size[d], n[d]) - 1
        );
        if (l1[d] < l0[d])
        {
            return 0;
        }
    }

    // x nodes of the whole sphere (the same pieces on every processor)
    scalarList Xs(s1.x() - s0.x() + 2);
    forAll(Xs, i)
    {
        Xs[i] = o.x() + (s0.x() + i)*h.x() - c.x();
    }

    // Corner values of the local cells
    const label ni = l1.x() - l0.x() + 2;
    const label nj = l1.y() - l0.y() + 2;
    const label nk = l1.z() - l0.z() + 2;
    scalarList corner(ni*nj*nk);
    scalarList C;
    for (label k = 0; k < nk; ++k)
    {
        const scalar Z = o.z() + (l0.z() + k)*h.z() - c.z();
        for (label j = 0; j < nj; ++j)
        {
            const scalar Y = o.y() + (l0.y() + j)*h.y() - c.y();
            lineVolumes(Xs, Y, Z, r, C);
            for (label i = 0; i < ni; ++i)
            {
                corner[i + ni*(j + nj*k)] = C[l0.x() - s0.x() + i];
            }
        }
    }

    const scalar cellVolume = h.x()*h.y()*h.z();
    scalar added = 0;
    auto at = [&](label i, label j, label k)
    {
        return corner[i + ni*(j + nj*k)];
    };
    for (label k = 0; k < nk - 1; ++k)
    {
        for (label j = 0; j < nj - 1; ++j)
        {
            for (label i = 0; i < ni - 1; ++i)
            {
                const scalar v =
                    at(i + 1, j + 1, k + 1) - at(i, j + 1, k + 1)
                  - at(i + 1, j, k + 1) + at(i, j, k + 1)
                  - at(i + 1, j + 1, k) + at(i, j + 1, k)
                  + at(i + 1, j, k) - at(i, j, k);
                if (v != 0)
                {
                    const label celli = grid_.cellLabel
                    (
                        labelVector(l0.x() + i, l0.y() + j, l0.z() + k)
                    );
                    phi[celli] += v/cellVolume;
                    added += v;
                }
            }
        }
    }
    return added;
}


Foam::scalar Foam::sphereVolumeFraction::add
(
    const point& centre,
    const scalar d,
    scalarField& phi
) const
{
    const vector L
    (
        cmptMultiply(grid_.spacing(), vector(grid_.nCells()))
    );
    const scalar r = 0.5*d;

    // The images that reach into the domain: shifts of -L, 0, L in each
    // periodic direction
    scalar added = 0;
    for (label a = -1; a <= 1; ++a)
    {
        for (label b = -1; b <= 1; ++b)
        {
            for (label e = -1; e <= 1; ++e)
            {
                const labelVector m(a, b, e);
                bool ok = true;
                vector shift(Zero);
                for (direction dir = 0; dir < 3; ++dir)
                {
                    if (m[dir] != 0 && !grid_.periodic(dir))
                    {
                        ok = false;
                    }
                    shift[dir] = m[dir]*L[dir];
                }
                if (ok)
                {
                    added += addImage(centre + shift, r, phi);
                }
            }
        }
    }
    return added;
}


// ************************************************************************* //
