/*---------------------------------------------------------------------------*\
Class
    Foam::contactBatch

Description
    A batch of contacts evaluated by one call of contactModel::evaluate():
    a structure of arrays of at most capacity() contacts, so that the cloud
    calls the (run-time selected) contact law once per batch instead of once
    per contact, and the law's force inlines into its loop.

    The cloud fills the inputs of each contact: the gap at the end of the
    substep and at its start, the unit normal from the first body towards
    the second, the relative velocity of the first body's surface at the
    contact point, the effective mass and the dashpot scales sn, st <= 1.
    The law writes the force on the first body (the substep force of
    contactModel::pairForce()), the dashpot coefficients c_n and c_t of the
    pair and the elastic energy stored at the end of the substep (zero when
    the surfaces are no longer in contact).

    The arrays have the batch's capacity; only the first size() entries
    are meaningful.

Usage
    \verbatim
    contactBatch batch;                 // capacity 256
    batch.clear();
    const label c = batch.append(gap, gapOld, n, uRel, mEff, sn, st);
    if (batch.full()) { ... }
    model.evaluate(batch);
    const vector& F = batch.F()[c];     // also cn(), ct(), energy()
    \endverbatim

SourceFiles
    contactBatch.H

\*---------------------------------------------------------------------------*/

#ifndef contactBatch_H
#define contactBatch_H

#include "scalarField.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class contactBatch
{
    // Private data

        //- Number of contacts in the batch
        label size_;

        // Inputs

            scalarField gap_;
            scalarField gapOld_;
            vectorField n_;
            vectorField uRel_;
            scalarField mEff_;
            scalarField sn_;
            scalarField st_;

        // Outputs

            vectorField F_;
            scalarField cn_;
            scalarField ct_;
            scalarField energy_;


public:

    // Constructors

        //- Construct empty with room for capacity contacts
        explicit contactBatch(const label capacity = 256)
        :
            size_(0),
            gap_(capacity),
            gapOld_(capacity),
            n_(capacity),
            uRel_(capacity),
            mEff_(capacity),
            sn_(capacity),
            st_(capacity),
            F_(capacity),
            cn_(capacity),
            ct_(capacity),
            energy_(capacity)
        {}


    // Member Functions

        //- Contacts in the batch
        inline label size() const
        {
            return size_;
        }

        //- Largest number of contacts
        inline label capacity() const
        {
            return gap_.size();
        }

        //- Is there no room for another contact?
        inline bool full() const
        {
            return size_ == gap_.size();
        }

        //- Remove all contacts
        inline void clear()
        {
            size_ = 0;
        }

        //- Add a contact (the batch must not be full); return its index
        inline label append
        (
            const scalar gap,
            const scalar gapOld,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar sn,
            const scalar st
        )
        {
            const label c = size_++;
            gap_[c] = gap;
            gapOld_[c] = gapOld;
            n_[c] = n;
            uRel_[c] = uRel;
            mEff_[c] = mEff;
            sn_[c] = sn;
            st_[c] = st;
            return c;
        }

        // Inputs

            inline const scalarField& gap() const { return gap_; }
            inline const scalarField& gapOld() const { return gapOld_; }
            inline const vectorField& n() const { return n_; }
            inline const vectorField& uRel() const { return uRel_; }
            inline const scalarField& mEff() const { return mEff_; }
            inline const scalarField& sn() const { return sn_; }
            inline const scalarField& st() const { return st_; }

        // Outputs (written by contactModel::evaluate)

            inline vectorField& F() { return F_; }
            inline const vectorField& F() const { return F_; }
            inline scalarField& cn() { return cn_; }
            inline const scalarField& cn() const { return cn_; }
            inline scalarField& ct() { return ct_; }
            inline const scalarField& ct() const { return ct_; }
            inline scalarField& energy() { return energy_; }
            inline const scalarField& energy() const { return energy_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
