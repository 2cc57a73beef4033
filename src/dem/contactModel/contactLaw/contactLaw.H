// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::contactLaw

Description
    Base of a contact law Law (CRTP) whose force inlines into the cloud's
    contact loop: evaluate() runs demContacts::run<Law>, instantiated in the
    translation unit of the law (where its virtual functions are emitted),
    so that Law's non-virtual pairForce() (contactModel::substepForce with
    the law's force) inlines into the loop over the contacts.

    A law may also give a vector kernel: with

        static const bool hasLaneForce = true;

        template<class Ln>
        void laneForce
        (
            const typename Ln::V& cn,       // dashpots of the pairs
            const typename Ln::V& ct,
            const typename Ln::V& overlap,
            const typename Ln::V n[3],
            const typename Ln::V uRel[3],
            const typename Ln::V& sn,       // dashpot scales
            const typename Ln::V& st,
            typename Ln::V F[3]
        ) const;

    (force() for the lanes of a demLanes class Ln: the same operations in
    the same order, the branches as selections of lanes) the loop takes
    eight or four pairs at a time (demContactsKernel.H) and gives the same
    bits as its scalar path.  Without it the loop is scalar.

Usage
    \verbatim
    class myLaw final
    :
        public contactLaw<myLaw>
    {
    public:
        TypeName("myLaw");
        myLaw(const dictionary& coeffs, const reference& ref)
        :
            contactLaw<myLaw>(coeffs, ref)
        {}
        // force(), damping(), energy(), duration(), writeInfo(), and an
        // inline pairForce(gap, gapOld, n, uRel, mEff, cn, ct, sn, st);
        // optionally hasLaneForce and laneForce<Ln>()
    };
    \endverbatim

SourceFiles
    demContactsTemplates.C (included)

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_H
#define contactLaw_H

#include "contactModel.H"
#include "demContacts.H"
#include "demContactsTemplates.C"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class Law>
class contactLaw
:
    public contactModel
{
public:

    // Constructors

        //- Construct from the <type>Coeffs subdictionary
        contactLaw(const dictionary& coeffs, const reference& ref)
        :
            contactModel(coeffs, ref)
        {}


    //- Destructor
    virtual ~contactLaw() = default;


    // Member Functions

        //- The contacts of the substep set in contacts, with the loop of
        //  this law's class
        virtual void evaluate(demContacts& contacts) const
        {
            contacts.run(static_cast<const Law&>(*this));
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
