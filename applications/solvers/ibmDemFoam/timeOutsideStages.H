// SPDX-License-Identifier: GPL-3.0-or-later
// Time from the end of the last step to the start of this one's stages
// (time step control): counted with the time after the stages (output,
// writes), so that the parts add up to the time loop; the first step starts
// the clock (start-up is not a step), and mode dem, without fluid stages,
// counts it with none
if (progressStep == 0 || !coupling.fluid())
{
    timers.skip();
}
else
{
    timers.stop(stepControlAndOutputTime);
}
