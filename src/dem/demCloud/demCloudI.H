// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::word& Foam::demCloud::name() const
{
    return name_;
}


inline const Foam::dictionary& Foam::demCloud::dict() const
{
    return dict_;
}


inline const Foam::demParticles& Foam::demCloud::particles() const
{
    return particles_;
}


inline const Foam::neighbourExchange& Foam::demCloud::exchange() const
{
    return ghosts_.exchange();
}


inline Foam::vectorField& Foam::demCloud::externalForce()
{
    return particles_.fExt();
}


inline Foam::vectorField& Foam::demCloud::externalTorque()
{
    return particles_.tExt();
}


inline Foam::scalar Foam::demCloud::rhoP() const
{
    return props_.rhoP();
}


inline Foam::scalar Foam::demCloud::rhoF() const
{
    return props_.rhoF();
}


inline bool Foam::demCloud::holdAll() const
{
    return holdAll_;
}


inline bool Foam::demCloud::prescribed() const
{
    return props_.prescribed();
}


inline const Foam::demDiagnostics& Foam::demCloud::diagnostics() const
{
    return diagnostics_;
}


// ************************************************************************* //
