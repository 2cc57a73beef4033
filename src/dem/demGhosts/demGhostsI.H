// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::neighbourExchange& Foam::demGhosts::exchange() const
{
    return exchange_;
}


inline Foam::neighbourExchange& Foam::demGhosts::exchange()
{
    return exchange_;
}


inline const Foam::labelUList& Foam::demGhosts::kept() const
{
    return kept_;
}


inline Foam::label Foam::demGhosts::size() const
{
    return x_.size();
}


inline const Foam::UList<Foam::demGhosts::sortKey>&
Foam::demGhosts::key() const
{
    return key_;
}


inline const Foam::scalarField& Foam::demGhosts::radius() const
{
    return radius_;
}


inline const Foam::scalarField& Foam::demGhosts::mass() const
{
    return mass_;
}


inline const Foam::UList<bool>& Foam::demGhosts::fixed() const
{
    return fixed_;
}


inline const Foam::vectorField& Foam::demGhosts::x() const
{
    return x_;
}


inline const Foam::vectorField& Foam::demGhosts::Uh() const
{
    return Uh_;
}


inline const Foam::UList<Foam::demGhosts::contactState>&
Foam::demGhosts::cs() const
{
    return cs_;
}


// ************************************************************************* //
