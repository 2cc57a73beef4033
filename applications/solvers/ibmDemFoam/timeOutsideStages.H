// Time from the end of the last step to the first stage of this one (time
// step control): counted with the time after the stages (output, writes),
// so that the sections add up to the time loop; the first step starts the
// clock (start-up is not a step)
if (progressStep == 0)
{
    sectionClock.timeIncrement();
}
else
{
    section(8);
}
