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


inline Foam::label Foam::demCloud::size() const
{
    return particles_.size();
}


inline const Foam::labelList& Foam::demCloud::id() const
{
    return particles_.id();
}


inline const Foam::neighbourExchange& Foam::demCloud::exchange() const
{
    return ghosts_.exchange();
}


inline const Foam::scalarField& Foam::demCloud::d() const
{
    return particles_.d();
}


inline const Foam::vectorField& Foam::demCloud::x() const
{
    return particles_.x();
}


inline const Foam::vectorField& Foam::demCloud::U() const
{
    return particles_.U();
}


inline const Foam::vectorField& Foam::demCloud::omega() const
{
    return particles_.omega();
}


inline const Foam::boolList& Foam::demCloud::fixed() const
{
    return particles_.fixed();
}


inline Foam::vectorField& Foam::demCloud::externalForce()
{
    return particles_.fExt();
}


inline const Foam::vectorField& Foam::demCloud::externalForce() const
{
    return particles_.fExt();
}


inline Foam::vectorField& Foam::demCloud::externalTorque()
{
    return particles_.tExt();
}


inline const Foam::vectorField& Foam::demCloud::externalTorque() const
{
    return particles_.tExt();
}


inline const Foam::vectorField& Foam::demCloud::Uold() const
{
    return particles_.Uold();
}


inline const Foam::vectorField& Foam::demCloud::omegaOld() const
{
    return particles_.omegaOld();
}


inline const Foam::vectorField& Foam::demCloud::externalImpulse() const
{
    return particles_.impulseF();
}


inline const Foam::vectorField&
Foam::demCloud::externalAngularImpulse() const
{
    return particles_.impulseT();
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


inline Foam::scalar Foam::demCloud::mass(const label i) const
{
    return particles_.mass(i);
}


inline Foam::scalar Foam::demCloud::inertia(const label i) const
{
    return particles_.inertia(i);
}


// ************************************************************************* //
