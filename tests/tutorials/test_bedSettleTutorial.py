# SPDX-License-Identifier: GPL-3.0-or-later
"""The bed generation tutorial runs serial and on 2 ranks, its regression
script passes (settled, all particles at rest in time 0, contact-sphere
solid fraction, penetration; the bounds live in the tutorial's validate),
both runs give the same 5000-particle bed to the last bit, and Allclean
restores the case.

Deliberately wrong input (the test must fail): --wrong leftover writes
constant/leftover before Allclean, which leaves it: Allclean must restore
the whole tree, every file under constant/ and system/ as well."""
import os
import subprocess
import sys

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

SOURCE = os.path.join(fc.PROJECT, "tutorials", "demFoam", "bedSettle")


def main():
    check = fc.Check("bedSettleTutorial")
    beds = []
    wrong = sys.argv[1:] == ["--wrong", "leftover"]
    for mode in ([], ["-parallel"]):
        case = os.path.join(fc.WORK, "tutorial-bedSettle" + "".join(mode))
        own = fc.copy_tutorial(SOURCE, case)
        proc = subprocess.run(["./Allrun"] + mode, cwd=case, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
        print("  ./Allrun %s:\n    %s" % (" ".join(mode),
                                          proc.stdout.strip().replace("\n", "\n    ")))
        check.that(proc.returncode == 0 and "FAIL" not in proc.stdout,
                   "Allrun %s: runs and validates" % " ".join(mode))
        check.that(os.path.isfile(os.path.join(case, "validation.json")),
                   "Allrun %s: validation.json written" % " ".join(mode))
        beds.append(dc.state(case, "0") if proc.returncode == 0 else None)
        if wrong:
            # what Allclean does not remove (it cleans by name)
            fc.write(case, "constant/leftover", "a 1;\n")
        fc.allclean_restores(check, case, own)
    check.that(beds[0] is not None and beds[0] == beds[1],
               "serial and 2-rank beds identical (%d particles)" % len(beds[0] or []))
    check.done()


if __name__ == "__main__":
    main()
