// SPDX-License-Identifier: GPL-3.0-or-later
#include "partTimers.H"
#include "Ostream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::partTimers::add(const string& name, const bool shown)
{
    names_.append(name);
    times_.append(0);
    shown_.append(shown);
    return names_.size() - 1;
}


void Foam::partTimers::write
(
    Ostream& os,
    const label nSteps,
    const label nCells
) const
{
    scalar sum = 0;
    for (const scalar t : times_)
    {
        sum += t;
    }
    const scalar total = max(sum, SMALL);
    const label n = max(nSteps, 1);
    os  << nl << "Timing of the time steps (wall clock, per step):" << nl;
    forAll(names_, i)
    {
        if (!shown_[i])
        {
            continue;
        }
        os  << "    " << names_[i].c_str() << ": "
            << times_[i]/n << " s ("
            << label(100*times_[i]/total + 0.5) << "%)" << nl;
    }
    os  << "    per cell-step: " << 1e9*total/n/nCells << " ns" << nl << endl;
}


// ************************************************************************* //
