// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::contactModel

Description
    Base of the soft-sphere contact laws.  Two surfaces are in contact when
    their gap is smaller than the force range Delta_c; the law gives the
    force on the first body from the penetration Delta_c - gap, the unit
    normal n (from the first body towards the second) and the relative
    velocity of the first body's surface at the contact point.  Walls and
    fixed particles are bodies of infinite mass (effective mass = the
    moving particle's).

    pairForce() adds the integrator's treatment of contacts that begin or
    end inside a substep: the velocity-dependent part of the force jumps
    there, and weighting the force at gap = Delta_c by the fraction of the
    substep actually in contact keeps the substepping second order.

    The cloud may scale the dashpots down (factors sn, st <= 1) where they
    are too stiff for the substep (see demCloud.H); damping() gives the
    coefficients it needs to judge that.

    The cloud keeps each pair's dashpot coefficients (damping() of its
    effective mass) and calls pairForce() with them.  Its contact loop
    (demContacts) is a template on the law, and evaluate() runs it: here
    with this base (the virtual force() and energy()); a law derived from
    contactLaw<Law> runs it instantiated for its own class, so that its
    pairForce() inlines into the loop, and a law with a vector kernel
    (hasLaneForce, laneForce(): see contactLaw.H) takes several pairs at
    once.  All give the same numbers as pairForce() to the last bit.

Usage
    In constant/<cloudName>Properties:
    \verbatim
    contactModel    linearSpringDashpot;
    linearSpringDashpotCoeffs
    {
        forceRange      1e-4;   // Delta_c [m]; default: one grid spacing
        knByWeight      17000;  // see linearSpringDashpot.H
        epsD            0.3;
        muC             0.4;
    }
    \endverbatim

SourceFiles
    contactModel.C
    contactModelI.H
    contactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class demContacts;

class contactModel
{
public:

    //- Has the law a vector kernel (laneForce)?  The base has none
    static const bool hasLaneForce = false;

    //- Scales the laws may be given relative to
    struct reference
    {
        //- Net weight (submerged if buoyant) of the largest particle [N]
        scalar weight;

        //- Diameter of the largest particle [m]
        scalar diameter;

        //- Grid spacing: the default force range [m]
        scalar spacing;
    };


protected:

    // Protected data

        //- The <type>Coeffs subdictionary
        const dictionary coeffs_;

        //- Force range Delta_c [m]
        const scalar range_;


public:

    //- Runtime type information
    TypeName("contactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactModel,
            dictionary,
            (const dictionary& coeffs, const reference& ref),
            (coeffs, ref)
        );


    // Constructors

        //- Construct from the <type>Coeffs subdictionary
        contactModel(const dictionary& coeffs, const reference& ref);

        //- No copy construct
        contactModel(const contactModel&) = delete;

        //- No copy assignment
        void operator=(const contactModel&) = delete;


    // Selectors

        //- Stop unless keyword contactModel of dict names a known type
        static word modelType(const dictionary& dict);

        //- Select the type named by keyword contactModel of dict
        static autoPtr<contactModel> New
        (
            const dictionary& dict,
            const reference& ref
        );


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- Force range Delta_c
        inline scalar range() const;

        //- Force on the first body at penetration overlap >= 0, with the
        //  normal and tangential dashpots scaled by sn and st
        virtual vector force
        (
            const scalar overlap,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar sn,
            const scalar st
        ) const = 0;

        //- Normal and tangential dashpot coefficients [kg/s]
        virtual void damping
        (
            const scalar mEff,
            scalar& cn,
            scalar& ct
        ) const = 0;

        //- Elastic energy stored at penetration overlap
        virtual scalar energy(const scalar overlap) const = 0;

        //- Duration of a binary collision of effective mass mEff
        virtual scalar duration(const scalar mEff) const = 0;

        //- Print the parameters in use
        virtual void writeInfo(Ostream& os) const = 0;

        //- The contacts of the substep set in contacts, through this law
        //  (demContacts::run with the law's class: here the base)
        virtual void evaluate(demContacts& contacts) const;

        //- Force over a substep that ends at gap and began at gapOld
        //  (substepForce() with this law)
        inline vector pairForce
        (
            const scalar gap,
            const scalar gapOld,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar sn = 1,
            const scalar st = 1
        ) const;

        //- pairForce() for a pair whose dashpot coefficients cn, ct
        //  (damping() of mEff) are known; the base finds them again
        //  through force().  A final law with the same non-virtual
        //  function inlines into a loop over contacts.
        inline vector pairForce
        (
            const scalar gap,
            const scalar gapOld,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar cn,
            const scalar ct,
            const scalar sn,
            const scalar st
        ) const
        {
            return pairForce(gap, gapOld, n, uRel, mEff, sn, st);
        }

        //- pairForce() with the force of law (a class with the force()
        //  signature of contactModel; a final class inlines it)
        template<class Law>
        inline vector substepForce
        (
            const Law& law,
            const scalar gap,
            const scalar gapOld,
            const vector& n,
            const vector& uRel,
            const scalar mEff,
            const scalar sn,
            const scalar st
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#include "contactModelI.H"

#endif

// ************************************************************************* //
