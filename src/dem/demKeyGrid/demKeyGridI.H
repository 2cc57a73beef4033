// SPDX-License-Identifier: GPL-3.0-or-later

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::labelVector Foam::demKeyGrid::keyCell(const point& p) const
{
    labelVector c;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (p[d] - lo_[d])/keyCellSize_[d];
        c[d] = label(std::floor(max(scalar(0), min(s, keyCells_[d] - 0.5))));
    }
    return c;
}


inline Foam::labelVector Foam::demKeyGrid::nLocal() const
{
    return keyHi_ - keyLo_ + labelVector::one;
}


inline Foam::labelVector Foam::demKeyGrid::localCell(const point& p) const
{
    const labelVector n(nLocal());
    labelVector c(keyCell(p) - keyLo_);
    for (direction d = 0; d < 3; ++d)
    {
        c[d] = max(label(0), min(c[d], n[d] - 1));
    }
    return c;
}


inline const Foam::labelList& Foam::demKeyGrid::cellStart() const
{
    return keyCellStart_;
}


// ************************************************************************* //
