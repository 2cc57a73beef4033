// SPDX-License-Identifier: GPL-3.0-or-later
// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::contactModel::range() const
{
    return range_;
}


inline Foam::vector Foam::contactModel::pairForce
(
    const scalar gap,
    const scalar gapOld,
    const vector& n,
    const vector& uRel,
    const scalar mEff,
    const scalar sn,
    const scalar st
) const
{
    return substepForce(*this, gap, gapOld, n, uRel, mEff, sn, st);
}


template<class Law>
inline Foam::vector Foam::contactModel::substepForce
(
    const Law& law,
    const scalar gap,
    const scalar gapOld,
    const vector& n,
    const vector& uRel,
    const scalar mEff,
    const scalar sn,
    const scalar st
) const
{
    const bool now = gap < range_;
    const bool before = gapOld < range_;

    vector F(Zero);
    if (now)
    {
        F = law.force(range_ - gap, n, uRel, mEff, sn, st);
    }
    if (now != before)
    {
        // The force at this substep's end stands for half a substep either
        // side of it; the gap moved linearly over the substep, so the part
        // actually in contact is known.  Correct by the force at zero
        // penetration (the jump) times the difference.
        const scalar inContact =
            now
          ? (range_ - gap)/(gapOld - gap)
          : (range_ - gapOld)/(gap - gapOld);

        F += (inContact - 0.5)*law.force(0, n, uRel, mEff, sn, st);
    }
    return F;
}


// ************************************************************************* //
