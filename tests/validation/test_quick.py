#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The quick mode of each validation (run.py --quick: a coarse, short run
whose figure is checked against its own bound, README of each case) exits 0,
and none writes under tests/results.  Two run side by side (the machine's
two cores); each one's output is printed when it ends, with its wall and CPU
time (user + system, its solvers included)."""
import hashlib
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from testlib import foamcase as fc

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(fc.PROJECT, "tests", "results")
# the longest first, so that the two workers end together
CASES = ("galileanSettling", "laminarBedload", "hardCases", "settlingSphere", "tenCateE2",
         "sphereRe100", "channel180", "spinUpTrigger", "couetteSphere", "releasedBed", "fixedBed",
         "rotatingSphere", "stokesArray")


def results_tree():
    out = {}
    for name in sorted(os.listdir(RESULTS)):
        with open(os.path.join(RESULTS, name), "rb") as f:
            out[name] = hashlib.sha1(f.read()).hexdigest()
    return out


def quick(case):
    """Run one quick mode: (case, exit code, output, wall time, CPU time of
    the run and its solvers)."""
    start = time.time()
    proc = subprocess.Popen([sys.executable, os.path.join(HERE, case, "run.py"), "--quick"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return (case, proc.returncode, out, time.time() - start,
            usage.ru_utime + usage.ru_stime)


def main():
    chk = fc.Check("quick modes of the validations")
    before = results_tree()
    with ThreadPoolExecutor(max_workers=2) as pool:
        for case, code, out, wall, cpu in pool.map(quick, CASES):
            print("%s --quick (%.0f s wall, %.1f s CPU):\n%s" % (case, wall, cpu, out[-3000:]),
                  flush=True)
            chk.that(code == 0, "%s --quick exits 0 (exit %d)" % (case, code))
    after = results_tree()
    changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
    chk.that(not changed, "no quick mode wrote under tests/results%s"
             % (" (changed: %s)" % changed if changed else ""))
    chk.done()


if __name__ == "__main__":
    main()
