# SPDX-License-Identifier: GPL-3.0-or-later
"""A DEM run that goes wrong stops before the step's write: two spheres
closing at 200 D per unit time on a soft contact overlap by more than half
a diameter within the first step, and demFoam stops (under FOAM_SIGFPE,
by a FatalError, not a signal) naming the time, both particles and the
overlap, with no time folder written.  With the build before this check the
run went on and wrote its end time."""
import os

from testlib import demcase as dc  # noqa: E402
fc = dc.fc


def main():
    chk = fc.Check("goneWrong")
    props = dc.properties("forceRange 0.1; kn 1e4; epsD 0.3; muC 0.4;", "")
    c = dc.case("goneWrong-00", (4, 4, 4), (4.0, 4.0, 4.0), props, 0.05, 0.01, 0.05)
    dc.write_state(c, [dict(x=(1, 2, 2), d=1.0, U=(100, 0, 0)),
                       dict(x=(3, 2, 2), d=1.0, U=(-100, 0, 0))])
    before = sorted(os.listdir(c))
    env = os.environ.get("FOAM_SIGFPE")
    os.environ["FOAM_SIGFPE"] = "1"
    try:
        proc = fc.run(c, ["demFoam"], "demFoam", check=False)
    finally:
        if env is None:
            del os.environ["FOAM_SIGFPE"]
        else:
            os.environ["FOAM_SIGFPE"] = env
    fatal = fc.fatal_error(proc.stdout)
    words = ["went wrong at time 0.01", "exceeds 0.5 of the smallest diameter 1",
             "particle id 0", "particle id 1", "Delta_c", "substepsPerContact"]
    missing = [w for w in words if w not in fatal]
    chk.that(proc.returncode == 1 and not missing,
             "FatalError (exit %d) naming %s%s" % (proc.returncode, words,
                                                   " (missing %s)" % missing if missing else ""))
    new = sorted(set(os.listdir(c)) - set(before) - {"log.demFoam"})
    chk.that(not new, "no time folder written%s" % (" (%s)" % new if new else ""))
    chk.done()


if __name__ == "__main__":
    main()
