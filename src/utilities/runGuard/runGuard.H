// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Namespace
    Foam::runGuard

Description
    A collective stop for checks of a run's state: every processor finds
    what is wrong with its own part, the flags are reduced, and if any is
    set every processor stops with one FatalError that lists what all of
    them found, so that the verdict and the message are the same
    everywhere and nothing runs on to a write.

Usage
    \verbatim
    OStringStream found;            // this processor's findings, or none
    if (bad) { found << "particle " << i << " at " << x << nl; }
    runGuard::stop(bad, "The particle state ... :", found.str(),
        "What to change ...");      // collective; returns if all is well
    \endverbatim

SourceFiles
    runGuard.C

\*---------------------------------------------------------------------------*/

#ifndef runGuard_H
#define runGuard_H

#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace runGuard
{
    //- Is bad set on any processor? (collective)
    bool any(const bool bad);

    //- If bad is set on any processor, stop every processor with a
    //  FatalError of head, each processor's found text and advice
    //  (collective)
    void stop
    (
        const bool bad,
        const string& head,
        const string& found,
        const string& advice
    );
}
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
