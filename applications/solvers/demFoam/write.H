// SPDX-License-Identifier: GPL-3.0-or-later
// A settled bed ends the run with a write
if (settle.settled(dem))
{
    runTime.writeAndEnd();
}
else
{
    runTime.write();
}
dem.write();
settle.write(dem, runTime);
