// SPDX-License-Identifier: GPL-3.0-or-later
// Progress line: simulated time, steps per second and time remaining

// (The last step found without Time::run(), which would execute the
// function objects once more)
if
(
    ++progressStep % progressInterval == 0
 || runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue()
)
{
    const scalar wall = max(progressClock.timeIncrement(), SMALL);
    const scalar simRate = (runTime.value() - progressSimTime)/wall;
    const label steps = progressStep % progressInterval
      ? progressStep % progressInterval : progressInterval;

    Info<< "Progress: t = " << runTime.timeName()
        << "  " << steps/wall << " steps/s  remaining "
        << (runTime.endTime().value() - runTime.value())/max(simRate, VSMALL)
        << " s" << nl << endl;

    progressSimTime = runTime.value();
}

// The step's output and this line end the step
timers.stop(stepControlAndOutputTime);
