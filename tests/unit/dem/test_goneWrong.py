# SPDX-License-Identifier: GPL-3.0-or-later
"""A DEM run that goes wrong stops before the step's write: two spheres
closing at 200 D per unit time on a soft contact overlap by more than half
a diameter within the first step, and demFoam stops (under FOAM_SIGFPE,
by a FatalError, not a signal) naming the time, both particles and the
overlap, with no time folder written.  With the build before this check the
run went on and wrote its end time."""

from testlib import demcase as dc  # noqa: E402
fc = dc.fc


def main():
    chk = fc.Check("goneWrong")
    props = dc.properties("forceRange 0.1; kn 1e4; epsD 0.3; muC 0.4;", "")
    c = dc.case("goneWrong-00", (4, 4, 4), (4.0, 4.0, 4.0), props, 0.05, 0.01, 0.05)
    dc.write_state(c, [dict(x=(1, 2, 2), d=1.0, U=(100, 0, 0)),
                       dict(x=(3, 2, 2), d=1.0, U=(-100, 0, 0))])
    words = ["went wrong at time 0.01", "exceeds 0.5 of the smallest diameter 1",
             "particle id 0", "particle id 1", "Delta_c", "substepsPerContact"]
    fc.run_refused(chk, "overlap beyond D/2", c, ["demFoam"], words, times_only=True)
    chk.done()


if __name__ == "__main__":
    main()
