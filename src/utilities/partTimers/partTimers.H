// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::partTimers

Description
    Wall-clock time of the named parts of a repeated step: one clock, and
    each part, when it ends, takes the time since the last part ended, so
    that the parts add up to the steps.  write() reports each part per step
    with its share, and the whole per cell-step.

Usage
    \verbatim
    partTimers timers;
    const label solveTime = timers.add("Poisson solve");
    const label outputTime = timers.add("output", writesAnything);
    timers.skip();                  // start: what came before is no part
    ...                             // each step:
    timers.stop(solveTime);         // the Poisson solve ends here
    timers.stop(outputTime);
    timers.write(Info, nSteps, nCellsTotal);
    \endverbatim
    A part added as not shown is timed (and counted in the total) but
    not listed.

SourceFiles
    partTimers.C

\*---------------------------------------------------------------------------*/

#ifndef partTimers_H
#define partTimers_H

#include "clockTime.H"
#include "DynamicList.H"
#include "string.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Ostream;

class partTimers
{
    // Private data

        clockTime clock_;

        DynamicList<string> names_;
        DynamicList<scalar> times_;
        DynamicList<bool> shown_;


public:

    // Constructors

        //- No parts yet; the clock starts
        partTimers() = default;


    // Member Functions

        //- A part of the given name, listed in the report if shown; its
        //  handle for stop()
        label add(const string& name, const bool shown = true);

        //- The part ends now: it takes the time since the last stop (or
        //  skip)
        void stop(const label part)
        {
            times_[part] += clock_.timeIncrement();
        }

        //- The time since the last stop belongs to no part
        void skip()
        {
            clock_.timeIncrement();
        }

        //- Each shown part's time per step and share of all parts, and
        //  the time of all per cell-step
        void write
        (
            Ostream& os,
            const label nSteps,
            const label nCells
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
