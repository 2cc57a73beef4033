# SPDX-License-Identifier: GPL-3.0-or-later
"""The LC1 channel tutorial (no particles) runs serial and on 2 ranks, and its
regression script passes: the decay rate of the mode set at the start against
the exact rate nu k^2 (within the discrete Laplacian's error) and against the
exact rate of the discretised equations (within the Crank-Nicolson error),
the plane-averaged profile and the driving gradient against laminar
Poiseuille flow (the bounds live in the tutorial's validate).

Deliberately wrong input (the test must fail): --wrong leftover writes
constant/leftover before Allclean, which leaves it: Allclean must restore
the whole tree, every file under constant/ and system/ as well."""
import os
import subprocess
import sys

from testlib import foamcase as fc

SOURCE = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam", "LC1channel")


def main():
    check = fc.Check("LC1channel")
    wrong = sys.argv[1:] == ["--wrong", "leftover"]
    for mode in ([], ["-parallel"]):
        case = os.path.join(fc.WORK, "tutorial-LC1channel" + "".join(mode))
        own = fc.copy_tutorial(SOURCE, case)
        proc = subprocess.run(["./Allrun"] + mode, cwd=case, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
        print("  ./Allrun %s:\n    %s" % (" ".join(mode), proc.stdout.strip().replace("\n", "\n    ")))
        check.that(proc.returncode == 0 and "PASS" in proc.stdout,
                   "Allrun %s: runs and validates" % " ".join(mode))
        check.that(os.path.isfile(os.path.join(case, "validation.json")),
                   "Allrun %s: validation.json written" % " ".join(mode))
        if wrong:
            # what Allclean does not remove (it cleans by name)
            fc.write(case, "constant/leftover", "a 1;\n")
        fc.allclean_restores(check, case, own)
    check.done()


if __name__ == "__main__":
    main()
