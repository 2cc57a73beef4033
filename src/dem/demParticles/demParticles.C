// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demParticles: creation, reordering, derived values and migration
\*---------------------------------------------------------------------------*/

#include "demParticles.H"
#include "contactModel.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- a = a[order] through scratch (swapped in: no allocation when the
    //  size stays)
    template<class ListType, class T>
    void permute(ListType& a, const labelUList& order, List<T>& scratch)
    {
        scratch.setSize(order.size());
        forAll(order, k)
        {
            scratch[k] = a[order[k]];
        }
        a.swap(scratch);
    }

    //- Append the sublist of l at idx
    template<class T>
    void appendSub(List<T>& out, const UList<T>& l, const labelUList& idx)
    {
        const label n0 = out.size();
        out.setSize(n0 + idx.size());
        forAll(idx, k)
        {
            out[n0 + k] = l[idx[k]];
        }
    }

    //- Append all of l
    template<class T>
    void appendAll(List<T>& out, const UList<T>& l)
    {
        appendSub(out, l, identity(l.size()));
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demParticles::demParticles(const scalar rhoP)
:
    rhoP_(rhoP)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demParticles::density(const scalar rhoP)
{
    rhoP_ = rhoP;
}


void Foam::demParticles::create
(
    const labelUList& id,
    const scalarField& d,
    const vectorField& x,
    const boolList& fixed
)
{
    id_ = id;
    d_ = d;
    x_ = x;
    fixed_ = fixed;
    const label n = x_.size();
    U_.setSize(n, Zero);
    omega_.setSize(n, Zero);
    fc_.setSize(n, Zero);
    tc_.setSize(n, Zero);
    const contactState rest{vector::zero, vector::zero, 0, 0};
    cs_.setSize(n, rest);
}


void Foam::demParticles::completeState()
{
    fExt_.setSize(size(), Zero);
    tExt_.setSize(size(), Zero);
    if (Uold_.size() != size())
    {
        Uold_ = U_;
        omegaOld_ = omega_;
    }
    clearExternalImpulse();
    forAll(cs_, i)
    {
        cs_[i].Up = U_[i];
        cs_[i].omegaP = omega_[i];
    }
}


void Foam::demParticles::clearExternalImpulse()
{
    impulseF_.setSize(size());
    impulseT_.setSize(size());
    impulseF_ = Zero;
    impulseT_ = Zero;
}


void Foam::demParticles::subset(const labelUList& keep)
{
    permute(id_, keep, scratchL_);
    permute(d_, keep, scratchS_);
    permute(x_, keep, scratchV_);
    permute(U_, keep, scratchV_);
    permute(omega_, keep, scratchV_);
    permute(fixed_, keep, scratchB_);
    permute(fExt_, keep, scratchV_);
    permute(tExt_, keep, scratchV_);
    permute(Uold_, keep, scratchV_);
    permute(omegaOld_, keep, scratchV_);
    permute(impulseF_, keep, scratchV_);
    permute(impulseT_, keep, scratchV_);
    permute(fc_, keep, scratchV_);
    permute(tc_, keep, scratchV_);
    permute(cs_, keep, scratchC_);
    permute(key_, keep, scratchK_);
    // The derived values move with their particles (cheaper than anew)
    scalarField* derived[6] =
        {&radius_, &mass_, &invMass_, &invInertia_, &wallCn_, &wallCt_};
    for (scalarField* f : derived)
    {
        permute(*f, keep, scratchS_);
    }
}


void Foam::demParticles::setDerived(const contactModel& law, const label start)
{
    const label n = size();
    radius_.setSize(n);
    mass_.setSize(n);
    invMass_.setSize(n);
    invInertia_.setSize(n);
    wallCn_.setSize(n);
    wallCt_.setSize(n);
    for (label i = start; i < n; ++i)
    {
        law.damping(mass(i), wallCn_[i], wallCt_[i]);
        radius_[i] = 0.5*d_[i];
        mass_[i] = mass(i);
        invMass_[i] = fixed_[i] ? 0 : 1/mass_[i];
        invInertia_[i] = fixed_[i] ? 0 : 1/inertia(i);
    }
}


void Foam::demParticles::pack(Ostream& os, const labelUList& s) const
{
    scalarList c(8*s.size());
    forAll(s, k)
    {
        const contactState& cs = cs_[s[k]];
        const scalar v[8] =
        {
            cs.Up.x(), cs.Up.y(), cs.Up.z(), cs.omegaP.x(),
            cs.omegaP.y(), cs.omegaP.z(), cs.dampN, cs.dampT
        };
        for (label m = 0; m < 8; ++m)
        {
            c[8*k + m] = v[m];
        }
    }
    os  << labelList(UIndirectList<label>(id_, s))
        << boolList(UIndirectList<bool>(fixed_, s))
        << scalarField(d_, s) << c
        << vectorField(x_, s) << vectorField(U_, s)
        << vectorField(omega_, s) << vectorField(fExt_, s)
        << vectorField(tExt_, s) << vectorField(fc_, s)
        << vectorField(tc_, s) << vectorField(Uold_, s)
        << vectorField(omegaOld_, s) << vectorField(impulseF_, s)
        << vectorField(impulseT_, s);
}


void Foam::demParticles::unpack(Istream& is)
{
    appendAll(id_, labelList(is));
    appendAll(fixed_, boolList(is));
    appendAll<scalar>(d_, scalarField(is));
    const scalarList c(is);
    List<contactState> cs(c.size()/8);
    forAll(cs, k)
    {
        const scalar* v = &c[8*k];
        cs[k] = contactState
        {
            vector(v[0], v[1], v[2]), vector(v[3], v[4], v[5]), v[6], v[7]
        };
    }
    appendAll(cs_, cs);
    vectorField* v[11] =
    {
        &x_, &U_, &omega_, &fExt_, &tExt_, &fc_, &tc_, &Uold_,
        &omegaOld_, &impulseF_, &impulseT_
    };
    for (vectorField* f : v)
    {
        appendAll<vector>(*f, vectorField(is));
    }
}


// ************************************************************************* //
