// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Functions
    Foam::nextWriteDeltaT, Foam::snapToWrittenTime

Description
    nextWriteDeltaT: the time step dt shortened or stretched, as OpenFOAM's
    Time::adjustDeltaT does for writeControl adjustableRunTime, so that a
    whole number of steps reaches the next write time: within a factor 2
    up and 5 down of dt.  The next write time is k writeInterval on the
    grid of the run's first start (startTime in system/controlDict) rather
    than the restart's start time plus an index: a run restarted from a
    written time then takes the same steps to the last bit as the
    uninterrupted run (Time::adjustDeltaT counts from the restart, which
    moves a step after a write by one unit in the last place).
    Any other writeControl: dt unchanged.

    snapToWrittenTime: at a write time, the time value set to that of its
    name (OpenFOAM restarts from the time the folder's name gives, not the
    17-digit value of uniform/time), when the two agree to round-off.
    With both, a restart from a write continues as the uninterrupted run;
    with a fixed step, snapToWrittenTime alone does.

Usage
    \verbatim
    runTime.setDeltaT(nextWriteDeltaT(runTime, dt), false);
    ++runTime;
    snapToWrittenTime(runTime);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef writeTimes_H
#define writeTimes_H

#include "Time.H"
#include "IStringStream.H"

namespace Foam
{

//- t as a restart reads it back: the value of its time name (timePrecision
//  digits), when that is t to round-off; t otherwise
inline scalar asWritten(const Time& runTime, const scalar t)
{
    const scalar named = readScalar(IStringStream(runTime.timeName(t))());
    return mag(named - t) <= 1e-12*max(mag(t), runTime.deltaTValue()) ? named : t;
}


//- At a write time: the time set to the value of its name, so that the
//  uninterrupted run goes on from the time a restart from this write reads
inline void snapToWrittenTime(Time& runTime)
{
    if (runTime.writeTime())
    {
        runTime.setTime(asWritten(runTime, runTime.value()), runTime.timeIndex());
    }
}


inline scalar nextWriteDeltaT(const Time& runTime, const scalar dt)
{
    const dictionary& dict = runTime.controlDict();
    if (dict.get<word>("writeControl") != "adjustableRunTime")
    {
        return dt;
    }
    const scalar interval = dict.get<scalar>("writeInterval");
    const scalar t = runTime.value();
    const scalar t0 = runTime.startTime().value();

    // The writes of this run fall at t0 + k interval (Time::writeTime);
    // when t0 lies on the grid of the first start, count from there
    const scalar first = dict.getOrDefault<scalar>("startTime", 0);
    const scalar offset = (t0 - first)/interval;
    const label done = label((t - t0 + 0.5*dt)/interval);
    const scalar next = asWritten
    (
        runTime,
        mag(offset - std::round(offset)) < 1e-6
      ? first + (label(std::round(offset)) + done + 1)*interval
      : t0 + (done + 1)*interval
    );

    const scalar toNext = max(scalar(0), next - t);
    const scalar nSteps = toNext/dt;
    if (nSteps >= labelMax)
    {
        return dt;
    }
    const scalar newDt = toNext/max(label(1), label(std::round(nSteps)));
    return newDt >= dt ? min(newDt, 2*dt) : max(newDt, 0.2*dt);
}

} // End namespace Foam

#endif

// ************************************************************************* //
