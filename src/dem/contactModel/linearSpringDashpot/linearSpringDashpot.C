// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    linearSpringDashpot: linear spring, dashpot and Coulomb-capped friction
\*---------------------------------------------------------------------------*/

#include "linearSpringDashpot.H"
#include "checkedInput.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{
    defineTypeNameAndDebug(linearSpringDashpot, 0);
    addToRunTimeSelectionTable(contactModel, linearSpringDashpot, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModels::linearSpringDashpot::linearSpringDashpot
(
    const dictionary& coeffs,
    const reference& ref
)
:
    contactLaw<linearSpringDashpot>(coeffs, ref),
    kn_(0),
    epsD_(0),
    xi_(0),
    cn_(-1),
    ct_(-1),
    muC_(0)
{
    checkedInput::checkKeywords
    (
        coeffs,
        {"forceRange", "kn", "knByWeight", "epsD", "cn", "ct", "muC"}
    );
    const scalar inf = checkedInput::inf;

    if (checkedInput::oneOf(coeffs, {"kn", "knByWeight"}) == "kn")
    {
        kn_ = checkedInput::get<scalar>(coeffs, "kn", 0, inf, true);
    }
    else
    {
        const scalar r =
            checkedInput::get<scalar>(coeffs, "knByWeight", 0, inf, true);
        if (!(ref.weight > 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "Keyword 'knByWeight' in dictionary " << coeffs.name()
                << " needs particles with a non-zero net weight (check g,"
                << " rhoP, rhoF and buoyancy); give 'kn' [N/m] instead"
                << exit(FatalIOError);
        }
        kn_ = r*ref.weight/ref.diameter;
    }

    if (checkedInput::oneOf(coeffs, {"epsD", "cn"}) == "epsD")
    {
        epsD_ = checkedInput::get<scalar>(coeffs, "epsD", 0, 1, true);
        const scalar l = std::log(epsD_);
        xi_ = -l/std::sqrt(sqr(constant::mathematical::pi) + sqr(l));
    }
    else
    {
        cn_ = checkedInput::get<scalar>(coeffs, "cn", 0, inf);
    }

    ct_ = checkedInput::getOrDefault<scalar>(coeffs, "ct", -1, 0, inf);
    muC_ = checkedInput::get<scalar>(coeffs, "muC", 0, inf);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::contactModels::linearSpringDashpot::duration
(
    const scalar mEff
) const
{
    const scalar w2 = kn_/mEff - sqr(cn(mEff)/(2*mEff));
    if (w2 <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'cn' in dictionary " << coeffs_.name() << " is "
            << cn_ << ": the contact is overdamped for effective mass "
            << mEff << "; allowed range is [0, " << 2*std::sqrt(mEff*kn_)
            << ")" << exit(FatalIOError);
    }
    return constant::mathematical::pi/std::sqrt(w2);
}


void Foam::contactModels::linearSpringDashpot::writeInfo(Ostream& os) const
{
    os  << "    force range Delta_c " << range_ << " m, k_n " << kn_
        << " N/m";
    if (cn_ < 0)
    {
        os  << ", eps_d " << epsD_ << " (damping ratio " << xi_ << ")";
    }
    else
    {
        os  << ", c_n " << cn_ << " kg/s";
    }
    os  << ", c_t ";
    if (ct_ < 0)
    {
        os  << "= c_n";
    }
    else
    {
        os  << ct_ << " kg/s";
    }
    os  << ", mu_c " << muC_ << nl;
}


// ************************************************************************* //
