/*---------------------------------------------------------------------------*\
    contactModel: base of the soft-sphere contact laws
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "demInput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactModel::contactModel
(
    const dictionary& coeffs,
    const reference& ref
)
:
    coeffs_(coeffs),
    range_
    (
        demInput::getOrDefault<scalar>
        (
            coeffs, "forceRange", ref.spacing, 0, demInput::inf, true
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactModel::evaluate(contactBatch& batch) const
{
    const scalarField& gap = batch.gap();
    const scalarField& gapOld = batch.gapOld();
    const vectorField& n = batch.n();
    const vectorField& uRel = batch.uRel();
    const scalarField& mEff = batch.mEff();
    const scalarField& sn = batch.sn();
    const scalarField& st = batch.st();
    vectorField& F = batch.F();
    scalarField& cn = batch.cn();
    scalarField& ct = batch.ct();
    scalarField& energy = batch.energy();

    for (label c = 0; c < batch.size(); ++c)
    {
        F[c] = pairForce(gap[c], gapOld[c], n[c], uRel[c], mEff[c], sn[c], st[c]);
        damping(mEff[c], cn[c], ct[c]);
        energy[c] = gap[c] < range_ ? this->energy(range_ - gap[c]) : 0;
    }
}


// ************************************************************************* //
