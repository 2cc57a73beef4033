// SPDX-License-Identifier: GPL-3.0-or-later
// Wall-clock time of the parts of a step, reported at the end (the parts
// the mode solves are listed); each part ends with timers.stop
partTimers timers;
const label explicitTermsTime = timers.add("explicit terms", coupling.fluid());
const label momentumTime = timers.add("momentum solve", coupling.fluid());
const label fluxAndDivergenceTime =
    timers.add("flux and divergence", coupling.fluid());
const label poissonSolveTime = timers.add("Poisson solve", coupling.fluid());
const label correctionsTime = timers.add("corrections", coupling.fluid());
const label forcingTime = timers.add("immersed-boundary forcing", forcing);
const label particleEquationsTime =
    timers.add("particle equations", immersed);
const label demTime = timers.add("DEM", coupling.particles());
const label stepControlAndOutputTime =
    timers.add("time-step control and output", coupling.fluid());

// Wall-clock bookkeeping of the progress line
clockTime progressClock;
scalar progressSimTime = runTime.value();
label progressStep = 0;
