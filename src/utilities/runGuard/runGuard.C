// SPDX-License-Identifier: GPL-3.0-or-later
#include "runGuard.H"
#include "Pstream.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::runGuard::any(const bool bad)
{
    return returnReduce(bad, orOp<bool>());
}


void Foam::runGuard::stop
(
    const bool bad,
    const string& head,
    const string& found,
    const string& advice
)
{
    if (!any(bad))
    {
        return;
    }
    // Every processor prints the whole list: whichever aborts first, the
    // message is complete
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = found;
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    FatalErrorInFunction << head.c_str() << nl;
    forAll(all, proci)
    {
        FatalError<< all[proci].c_str();
    }
    FatalError<< advice.c_str() << exit(FatalError);
}


// ************************************************************************* //
