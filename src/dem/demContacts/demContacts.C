// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demContacts: construction, the dispatch to the law, and the loop for a
    law through its virtual functions
\*---------------------------------------------------------------------------*/

#include "demContacts.H"
#include "contactModel.H"
#include "demContactsTemplates.C"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demContacts::demContacts
(
    const point& lo,
    const point& hi,
    const labelUList& wallDirs
)
:
    range_(0),
    lanes_(0),
    lo_(lo),
    hi_(hi),
    wallDirs_(wallDirs),
    particles_(nullptr),
    jobs_(nullptr),
    wallCandidates_(nullptr),
    dt_(0),
    diagnose_(false),
    nContacts_(0),
    maxOverlap_(0),
    elasticEnergy_(0),
    nLimited_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demContacts::setLaw(const scalar range, const label lanes)
{
    range_ = range;
    lanes_ = lanes;
}


void Foam::demContacts::clear(const label n)
{
    acc_.setSize(n);
    for (contactEnd& a : acc_)
    {
        for (scalar& v : a.v)
        {
            v = 0;
        }
    }
}


void Foam::demContacts::evaluate
(
    const contactModel& law,
    const demParticles& particles,
    const UList<contactJob>& jobs,
    const labelUList& wallCandidates,
    const scalar dt,
    const bool diagnose
)
{
    particles_ = &particles;
    jobs_ = &jobs;
    wallCandidates_ = &wallCandidates;
    dt_ = dt;
    diagnose_ = diagnose;

    // The law runs the loop instantiated for its class
    law.evaluate(*this);
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * * //

// Laws not derived from contactLaw: through the virtual functions
template void Foam::demContacts::run(const contactModel&);


// ************************************************************************* //
