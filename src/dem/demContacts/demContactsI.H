// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::List<Foam::demContacts::contactEnd>& Foam::demContacts::acc()
{
    return acc_;
}


inline const Foam::DynamicList<Foam::label>& Foam::demContacts::wallP() const
{
    return wallP_;
}


inline const Foam::DynamicList<Foam::demContacts::contactEnd>&
Foam::demContacts::wallEnds() const
{
    return wallEnds_;
}


inline Foam::scalar Foam::demContacts::nContacts() const
{
    return nContacts_;
}


inline Foam::scalar Foam::demContacts::maxOverlap() const
{
    return maxOverlap_;
}


inline Foam::scalar Foam::demContacts::elasticEnergy() const
{
    return elasticEnergy_;
}


inline Foam::scalar Foam::demContacts::nLimited() const
{
    return nLimited_;
}


// ************************************************************************* //
