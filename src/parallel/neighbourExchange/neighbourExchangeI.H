// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::processorBoxes& Foam::neighbourExchange::procBoxes() const
{
    return procBoxes_;
}


inline const Foam::point& Foam::neighbourExchange::boxLo(const label proci) const
{
    return boxLo_[proci];
}


inline const Foam::point& Foam::neighbourExchange::boxHi(const label proci) const
{
    return boxHi_[proci];
}


inline Foam::scalar Foam::neighbourExchange::reach() const
{
    return reach_;
}


inline const Foam::labelList& Foam::neighbourExchange::neighbours() const
{
    return neighbours_;
}


inline bool Foam::neighbourExchange::isNeighbour(const label proci) const
{
    return isNeighbour_[proci];
}


// ************************************************************************* //
