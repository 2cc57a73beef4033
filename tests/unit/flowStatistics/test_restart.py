# SPDX-License-Identifier: GPL-3.0-or-later
"""A restarted run continues the statistics without loss.

A closed turbulent-like channel (32 x 16 x 16 cells) with statistics from
t = 1 runs to t = 4 in one go, and again to t = 2, then restarted from its
write at t = 2 to t = 4.  The restarted run must
  * read back the running sums (the log says so);
  * give the uninterrupted run's profiles and u_tau at t = 4 to 1e-10;
  * write its per-step history into postProcessing/<name>/2/, continuing
    the first part's history/0 without a gap or a repeated step: together
    they hold the uninterrupted run's step times.

Deliberately wrong input (the test must fail): --wrong state removes the
sums written at t = 2 before the restart, so the averages start afresh.
"""
import os
import shutil

from testlib import channelcase as cc
from ibmDem import channelstats as cs
from testlib import foamcase as fc
from test_parallel import difference


def results(case):
    hists = [cs.read_history(p) for _, p in cs.output_times(case, what="history.dat")]
    return {"prof": cs.read_profiles(cs.output_times(case)[-1][1]), "hists": hists,
            "hist": {k: sum((h[k] for h in hists), []) for k in hists[0]}}


def main():
    args, check = cc.start("restart", ["state"])
    n = (32, 16, 16)

    whole = cc.make("channel-restart-whole", n, endTime=4.0, writeInterval=2.0,
                    averagingStart=1.0)
    fc.run(whole, ["ibmDemFoam"], "ibmDemFoam")

    parts = cc.make("channel-restart-parts", n, endTime=2.0, writeInterval=2.0,
                    averagingStart=1.0)
    fc.run(parts, ["ibmDemFoam"], "ibmDemFoam.1")
    if args.wrong:
        os.remove(os.path.join(parts, "2", "uniform", "channelStatistics"))
    cc.edit(parts, "system/controlDict", lambda t: t.replace("endTime 2.0;", "endTime 4.0;"))
    proc = fc.run(parts, ["ibmDemFoam"], "ibmDemFoam.2")

    check.that("continuing the averages" in proc.stdout,
               "the restart reads back the sums written at t = 2")
    a, b = results(whole), results(parts)
    diff, same = difference(a, b)
    check.that(same and diff < 1e-10, "profiles, u_tau and history at t = 4 equal the "
               "uninterrupted run's to %.1e (bound 1e-10)" % diff)
    first, second = b["hists"]
    check.that(len(b["hists"]) == 2 and first["time"][-1] == 2.0 and second["time"][0] > 2.0
               and b["hist"]["time"] == a["hist"]["time"],
               "history: %d steps to t = 2 in history/0, %d after it in history/2, "
               "the uninterrupted run's %d step times" % (len(first["time"]),
                                                         len(second["time"]),
                                                         len(a["hist"]["time"])))
    shutil.rmtree(whole, ignore_errors=True)
    check.done()


if __name__ == "__main__":
    main()
