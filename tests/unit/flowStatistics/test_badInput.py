# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad flowStatistics input stops with a FatalError naming the dictionary,
the keyword and the allowed values (in the error's own text), before any
step is taken, and writes nothing (fc.run_refused).

Each case is a small channel (16 x 8 x 8 cells) whose function-object entry
(or boundary, or restart state) is wrong: an unknown keyword, a missing or
negative averagingStart, a missing writeControl, executeControl (the
averages sample every step), a slip bottom, and a restart whose
averagingStart differs from the one the saved sums were taken from.

Deliberately wrong input (the test must fail): --wrong valid puts a valid
entry in place of the unknown keyword's case.
"""
import os
import re

from testlib import channelcase as cc
from testlib import foamcase as fc

VALID = "type flowStatistics; libs (\"libflowStatistics.so\"); writeControl writeTime;"


def entry(body):
    return "functions { channelStatistics { %s } }\n" % body


CASES = [
    ("unknown", entry(VALID + " averagingStart 1; averagingStrat 1;"),
     ["Unknown keyword 'averagingStrat'", "channelStatistics", "allowed keywords",
      "averagingStart"]),
    ("missing", entry(VALID),
     ["Keyword 'averagingStart' is missing", "channelStatistics", "[0, inf)"]),
    ("negative", entry(VALID + " averagingStart -1;"),
     ["Keyword 'averagingStart'", "is -1", "allowed range is [0, inf)"]),
    ("noWriteControl", entry("type flowStatistics; libs (\"libflowStatistics.so\"); "
                             "averagingStart 1;"),
     ["Keyword 'writeControl' is missing", "channelStatistics", "writeTime", "timeStep"]),
    ("executeControl", entry(VALID + " averagingStart 1; executeControl timeStep;"),
     ["Unknown keyword 'executeControl'", "allowed keywords"]),
]


def fails_clearly(check, name, case, expect):
    """A FatalError naming expect (in its own text), nothing written
    (fc.run_refused), and no step taken."""
    fc.run_refused(check, name, case, ["ibmDemFoam"], expect)
    with open(os.path.join(case, "log.ibmDemFoam")) as f:
        stepped = re.search(r"^Time = ", f.read(), re.M) is not None
    check.that(not stepped, "%s: stops before the first step" % name)


def main():
    args, check = cc.start("badInput", ["valid"])
    n = (16, 8, 8)
    for name, functions, expect in CASES:
        if args.wrong and name == "unknown":
            functions = entry(VALID + " averagingStart 1;")
        case = cc.make("channel-bad-%s" % name, n, endTime=0.5, functions=functions)
        fails_clearly(check, name, case, expect)

    # A slip bottom: no wall to take u_tau from
    case = cc.make("channel-bad-slipBottom", n, endTime=0.5)
    cc.edit(case, "0/U", lambda t: re.sub(r"(bottom\s*\{\s*type\s+)noSlip;", r"\1slip;", t))
    fails_clearly(check, "slipBottom", case,
                  ["the bottom boundary (y min) must be a wall", "channelStatistics"])

    # A restart whose averagingStart differs from the saved sums'
    case = cc.make("channel-bad-restart", n, endTime=0.5, writeInterval=0.5,
                   averagingStart=0.0)
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam.1")
    cc.edit(case, "system/controlDict", lambda t: t.replace("endTime 0.5;", "endTime 1.0;")
            .replace("averagingStart 0.0;", "averagingStart 0.25;"))
    fails_clearly(check, "restart", case,
                  ["were averaged from time 0", "averagingStart of channelStatistics is 0.25",
                   "uniform/channelStatistics"])
    check.done()


if __name__ == "__main__":
    main()
