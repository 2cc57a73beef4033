#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Regression: every tutorial (LC1channel, channel180, channel180open,
bedSettle, LC1, LC2, TO1) in its test mode, through its own Allrun, or
those named (a name that is no tutorial's fails before anything runs).
Two kinds of check: exact reproduction, its key numbers (flow rate,
driving pressure gradient, particle count, bed height, particle flux,
forcing residual, settle time, as each has them) against
tests/regression/references.json at the tolerances of tutorials.TOLERANCES
("the numbers changed"); and for the paper cases physics
(tutorials.physics: the bedload law of the report, the Shields number, the
bed height and its change, the particles against caseParameters, Theta and
u_tau against the driving gradient's momentum balance) within the bounds of
tutorials.PHYSICS and PHYSICS_MARGINS.  LC1 rerun after its last write is
removed restarts only the coupled stage and ends where the uninterrupted run
did (within tutorials.RESTART_TOL), and the series of postProcessing at
that write, taken out before the rerun, come back the same to the digit; its Allclean leaves the tutorial's own
files (the whole tree).  The references are
rewritten only by tests/regression/update, never here.  Fails when a
tutorial's Allrun fails, a number is missing or off, a physics figure is
outside its bounds, or a paper case writes no plots."""
import json
import os
import sys

import tutorials as tu  # noqa: E402
from testlib import foamcase as fc  # noqa: E402


def main():
    check = fc.Check("tutorials regression")
    refs = json.load(open(tu.REFERENCES))["tutorials"]
    results = tu.run_all(sys.argv[1:])
    for name, (numbers, out, wall) in results.items():
        check.that(numbers is not None, "%s: Allrun in test mode runs (%.0f s)%s" % (
            name, wall, "" if numbers else "\n" + out[-2000:]))
        if numbers is None:
            continue
        ref = refs.get(name, {})
        mine = tu.reproduced(numbers)
        check.that(set(ref) == set(mine), "%s: the key numbers %s are those stored (%s)"
                   % (name, sorted(mine), sorted(ref)))
        # Exact reproduction: a difference says the numbers changed
        for key in sorted(set(ref) & set(mine)):
            msg = tu.compare(name, key, mine[key], ref[key])
            check.that(msg is None, msg or "%s %s = %.10g (reference %.10g)"
                       % (name, key, mine[key], ref[key]))
        # Physics: the published laws, the bed, the particles, the momentum
        # balance, within bounds that a change of the physics crosses
        for ok, msg in tu.check_physics(name, numbers):
            check.that(ok, msg)
    if "LC1" in results and results["LC1"][0] is not None:
        # An interrupted coupled stage (its last write removed) restarts from
        # the write before; the earlier stages are not redone
        stages, dU, first, rerun, differ = tu.restart("LC1")
        check.that(stages == ["ibmDemFoam-coupled"], "LC1 rerun: only the coupled stage runs %s"
                   % stages)
        check.that(0 < rerun < 0.75 * first, "LC1 rerun: %d steps from the write before the "
                   "last (the whole stage: %d)" % (rerun, first))
        # bit-exact (RESTART_TOL 0)
        check.that(dU is not None and dU <= tu.RESTART_TOL,
                   "LC1 restarted from the write before the last: U at the last write as in "
                   "the uninterrupted run (%s relative, bound %g)"
                   % ("%.2e" % dU if dU is not None else "-", tu.RESTART_TOL))
        # the bed analysis at that write (the celerity over the lag from the
        # write before, whose profile the restart reads back) as well
        check.that(dU is not None and not differ, "LC1 restarted: every postProcessing "
                   "series' rows at the last write as the uninterrupted run wrote them%s"
                   % (" (they differ in %s)" % differ if differ else ""))
        fc.allclean_restores(check, os.path.join(tu.WORK, "LC1"), tu.tracked("LC1"),
                             "LC1: Allclean leaves the tutorial's files")
    check.done()


if __name__ == "__main__":
    main()
