// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::linkedCells::index(const labelVector& c) const
{
    return c.x() + nTotal_.x()*(c.y() + nTotal_.y()*c.z());
}


inline Foam::labelVector Foam::linkedCells::cellOf(const point& p) const
{
    labelVector c;
    for (direction d = 0; d < 3; ++d)
    {
        // Clamp before the conversion so that far points cannot overflow
        const scalar s = (p[d] - lo_[d])/size_[d];
        const label halo = wrap_[d] ? 0 : 1;
        const scalar sMin = -halo;
        const scalar sMax = n_[d] - 1 + halo;
        const label i = label(std::floor(max(sMin, min(sMax, s))));
        c[d] = wrap_[d] ? i : i + 1;
    }
    return c;
}


inline Foam::label Foam::linkedCells::cellIndex(const point& p) const
{
    return index(cellOf(p));
}


inline const Foam::labelList& Foam::linkedCells::neighbours(const label c) const
{
    return neighbours_[c];
}


inline Foam::label Foam::linkedCells::first(const label c) const
{
    return head_[c];
}


inline Foam::label Foam::linkedCells::next(const label i) const
{
    return next_[i];
}


inline Foam::label Foam::linkedCells::cellBegin(const label c) const
{
    return cellStart_[c];
}


inline Foam::label Foam::linkedCells::cellEnd(const label c) const
{
    return cellStart_[c + 1];
}


inline Foam::label Foam::linkedCells::cellSecondBegin(const label c) const
{
    return secondStart_[c];
}


inline Foam::label Foam::linkedCells::sorted(const label k) const
{
    return sorted_[k];
}


inline Foam::label Foam::linkedCells::cellOfPoint(const label i) const
{
    return cellOfPoint_[i];
}


inline Foam::label Foam::linkedCells::nCells() const
{
    return head_.size();
}


inline const Foam::vector& Foam::linkedCells::size() const
{
    return size_;
}


// ************************************************************************* //
