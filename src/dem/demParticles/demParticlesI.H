// SPDX-License-Identifier: GPL-3.0-or-later
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::demParticles::size() const
{
    return x_.size();
}


inline Foam::scalar Foam::demParticles::rhoP() const
{
    return rhoP_;
}


inline Foam::scalar Foam::demParticles::mass(const label i) const
{
    return rhoP_*constant::mathematical::pi/6*pow3(d_[i]);
}


inline Foam::scalar Foam::demParticles::inertia(const label i) const
{
    return 0.1*mass(i)*sqr(d_[i]);
}


inline const Foam::labelList& Foam::demParticles::id() const
{
    return id_;
}


inline const Foam::scalarField& Foam::demParticles::d() const
{
    return d_;
}


inline const Foam::vectorField& Foam::demParticles::x() const
{
    return x_;
}


inline Foam::vectorField& Foam::demParticles::x()
{
    return x_;
}


inline const Foam::vectorField& Foam::demParticles::U() const
{
    return U_;
}


inline Foam::vectorField& Foam::demParticles::U()
{
    return U_;
}


inline const Foam::vectorField& Foam::demParticles::omega() const
{
    return omega_;
}


inline Foam::vectorField& Foam::demParticles::omega()
{
    return omega_;
}


inline const Foam::boolList& Foam::demParticles::fixed() const
{
    return fixed_;
}


inline const Foam::vectorField& Foam::demParticles::fExt() const
{
    return fExt_;
}


inline Foam::vectorField& Foam::demParticles::fExt()
{
    return fExt_;
}


inline const Foam::vectorField& Foam::demParticles::tExt() const
{
    return tExt_;
}


inline Foam::vectorField& Foam::demParticles::tExt()
{
    return tExt_;
}


inline const Foam::vectorField& Foam::demParticles::Uold() const
{
    return Uold_;
}


inline Foam::vectorField& Foam::demParticles::Uold()
{
    return Uold_;
}


inline const Foam::vectorField& Foam::demParticles::omegaOld() const
{
    return omegaOld_;
}


inline Foam::vectorField& Foam::demParticles::omegaOld()
{
    return omegaOld_;
}


inline const Foam::vectorField& Foam::demParticles::impulseF() const
{
    return impulseF_;
}


inline Foam::vectorField& Foam::demParticles::impulseF()
{
    return impulseF_;
}


inline const Foam::vectorField& Foam::demParticles::impulseT() const
{
    return impulseT_;
}


inline Foam::vectorField& Foam::demParticles::impulseT()
{
    return impulseT_;
}


inline const Foam::vectorField& Foam::demParticles::fc() const
{
    return fc_;
}


inline Foam::vectorField& Foam::demParticles::fc()
{
    return fc_;
}


inline const Foam::vectorField& Foam::demParticles::tc() const
{
    return tc_;
}


inline Foam::vectorField& Foam::demParticles::tc()
{
    return tc_;
}


inline const Foam::List<Foam::demParticles::contactState>& Foam::demParticles::cs() const
{
    return cs_;
}


inline Foam::List<Foam::demParticles::contactState>& Foam::demParticles::cs()
{
    return cs_;
}


inline const Foam::scalarField& Foam::demParticles::radius() const
{
    return radius_;
}


inline const Foam::scalarField& Foam::demParticles::masses() const
{
    return mass_;
}


inline const Foam::scalarField& Foam::demParticles::invMass() const
{
    return invMass_;
}


inline const Foam::scalarField& Foam::demParticles::invInertia() const
{
    return invInertia_;
}


inline const Foam::scalarField& Foam::demParticles::wallCn() const
{
    return wallCn_;
}


inline const Foam::scalarField& Foam::demParticles::wallCt() const
{
    return wallCt_;
}


inline const Foam::List<Foam::demParticles::sortKey>& Foam::demParticles::key() const
{
    return key_;
}


inline Foam::List<Foam::demParticles::sortKey>& Foam::demParticles::key()
{
    return key_;
}

// ************************************************************************* //
