// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    linkedCells: cell lists for O(N) neighbour search
\*---------------------------------------------------------------------------*/

#include "linkedCells.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::linkedCells::linkedCells
(
    const point& lo,
    const point& hi,
    const scalar minSize,
    const FixedList<bool, 3>& wrap
)
:
    lo_(lo),
    size_(Zero),
    n_(Zero),
    wrap_(wrap),
    nTotal_(Zero),
    head_(),
    next_()
{
    for (direction d = 0; d < 3; ++d)
    {
        const scalar L = hi[d] - lo[d];
        n_[d] = max(label(1), label(L/minSize));
        size_[d] = max(L/n_[d], minSize);
        nTotal_[d] = wrap_[d] ? n_[d] : n_[d] + 2;
    }
    head_.setSize(nTotal_.x()*nTotal_.y()*nTotal_.z(), -1);

    neighbours_.setSize(head_.size());
    labelVector c;
    for (c.z() = 0; c.z() < nTotal_.z(); ++c.z())
    for (c.y() = 0; c.y() < nTotal_.y(); ++c.y())
    for (c.x() = 0; c.x() < nTotal_.x(); ++c.x())
    {
        neighbours_[index(c)] = findNeighbours(c);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::linkedCells::clear()
{
    head_ = -1;
    next_.clear();
}


void Foam::linkedCells::insert(const label i, const point& p)
{
    label& h = head_[index(cellOf(p))];
    next_.append(h);
    h = i;
}


void Foam::linkedCells::bin(const UList<point>& points)
{
    clear();
    next_.reserve(points.size());
    forAll(points, i)
    {
        insert(i, points[i]);
    }
}


Foam::labelList Foam::linkedCells::findNeighbours(const labelVector& c) const
{
    // Neighbour indices per direction, each once even when a wrapped
    // direction has fewer than three cells
    FixedList<FixedList<label, 3>, 3> idx;
    FixedList<label, 3> count(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        for (label o = -1; o <= 1; ++o)
        {
            label i = c[d] + o;
            if (wrap_[d])
            {
                i = (i + nTotal_[d]) % nTotal_[d];
            }
            else if (i < 0 || i >= nTotal_[d])
            {
                continue;
            }
            bool seen = false;
            for (label k = 0; k < count[d]; ++k)
            {
                seen = seen || idx[d][k] == i;
            }
            if (!seen)
            {
                idx[d][count[d]++] = i;
            }
        }
    }

    DynamicList<label> cells(27);
    for (label a = 0; a < count[2]; ++a)
    {
        for (label b = 0; b < count[1]; ++b)
        {
            for (label e = 0; e < count[0]; ++e)
            {
                cells.append(index(labelVector(idx[0][e], idx[1][b], idx[2][a])));
            }
        }
    }
    return labelList(cells);
}


void Foam::linkedCells::candidates
(
    const point& p,
    DynamicList<label>& near
) const
{
    for (const label c : neighbours_[cellIndex(p)])
    {
        for (label j = head_[c]; j >= 0; j = next_[j])
        {
            near.append(j);
        }
    }
}


void Foam::linkedCells::sort(const UList<point>& a, const UList<point>& b)
{
    const label na = a.size();
    const label n = na + b.size();
    cellOfPoint_.setSize(n);
    cellStart_.setSize(head_.size() + 1);
    cellStart_ = 0;
    for (label i = 0; i < n; ++i)
    {
        const label c = cellIndex(i < na ? a[i] : b[i - na]);
        cellOfPoint_[i] = c;
        ++cellStart_[c + 1];
    }
    for (label c = 0; c < head_.size(); ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    sorted_.setSize(n);
    fill_ = SubList<label>(cellStart_, head_.size());
    for (label i = 0; i < na; ++i)
    {
        sorted_[fill_[cellOfPoint_[i]]++] = i;
    }
    secondStart_ = fill_;
    for (label i = na; i < n; ++i)
    {
        sorted_[fill_[cellOfPoint_[i]]++] = i;
    }
}


// ************************************************************************* //
