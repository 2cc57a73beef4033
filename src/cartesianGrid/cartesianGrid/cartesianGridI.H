// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::point& Foam::cartesianGrid::origin() const
{
    return origin_;
}


inline const Foam::vector& Foam::cartesianGrid::spacing() const
{
    return spacing_;
}


inline const Foam::labelVector& Foam::cartesianGrid::nCells() const
{
    return nCells_;
}


inline bool Foam::cartesianGrid::periodic(const direction d) const
{
    return periodic_[d];
}


inline bool Foam::cartesianGrid::empty(const direction d) const
{
    return empty_[d];
}


inline Foam::point Foam::cartesianGrid::cellCentre(const labelVector& ijk) const
{
    return point
    (
        origin_.x() + (ijk.x() + 0.5)*spacing_.x(),
        origin_.y() + (ijk.y() + 0.5)*spacing_.y(),
        origin_.z() + (ijk.z() + 0.5)*spacing_.z()
    );
}


inline Foam::labelVector Foam::cartesianGrid::wrap(const labelVector& ijk) const
{
    labelVector w(ijk);
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            w[d] = ((w[d] % nCells_[d]) + nCells_[d]) % nCells_[d];
        }
    }
    return w;
}


inline const Foam::cartesianGrid::box& Foam::cartesianGrid::localBox() const
{
    return localBox_;
}


inline bool Foam::cartesianGrid::isLocal(const labelVector& ijk) const
{
    const box& b = localBox();
    for (direction d = 0; d < 3; ++d)
    {
        const label i = ijk[d] - b.start[d];
        if (i < 0 || i >= b.size[d])
        {
            return false;
        }
    }
    return true;
}


inline Foam::label Foam::cartesianGrid::cellLabel(const labelVector& ijk) const
{
    if (!isLocal(ijk))
    {
        return -1;
    }
    const box& b = localBox();
    return cellAt_
    [
        (ijk.x() - b.start.x())
      + b.size.x()*((ijk.y() - b.start.y()) + b.size.y()*(ijk.z() - b.start.z()))
    ];
}


inline Foam::labelVector Foam::cartesianGrid::ijk(const label celli) const
{
    const box& b = localBox();
    const label n = indexOf_[celli];
    const label nxy = b.size.x()*b.size.y();
    return labelVector
    (
        b.start.x() + n % b.size.x(),
        b.start.y() + (n % nxy)/b.size.x(),
        b.start.z() + n/nxy
    );
}


// ************************************************************************* //
