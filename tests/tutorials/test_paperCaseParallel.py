# SPDX-License-Identifier: GPL-3.0-or-later
"""A paper case on 4 ranks equals its serial run: LC1 in test mode through
its own Allrun, serial, on 4 ranks in x-slabs (Allrun's own decomposition
for a rank count other than the cluster's, n (4 1 1)) and on 4 ranks split
in x and z (n (2 1 2), the case's decomposeParDict).  The bed settles on a
mesh of its own (bed/) and is written again on the flow mesh
(demFoam -relocate) before decomposePar places it.

Checks: each Allrun runs; every particle of the bed reaches a processor
(their sum over the processors equals the bed's) and more than one
processor holds some; after the coupled stage, the reconstructed velocity
field and every particle's centre, velocity, spin and hydrodynamic force
agree with the serial run to TOL relative to their largest values, and no
particle is lost.

Deliberately wrong input (the test must fail): --wrong unrelocated leaves
out demFoam -relocate in the parallel runs (the bed stays on the bed's
mesh): the x-slabs then fail in decomposePar."""
import glob
import os
import subprocess
import sys

from testlib import foamcase as fc
from testlib import ibmcase as ic

TUTORIALS = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam")
# Relative to the largest value.  The ranks sum the forcing and the contacts
# in another order: round-off (1e-16) grows over the 248 coupled steps of
# collisions and sliding contacts, to 5.8e-12 measured (the hydrodynamic
# force); a wrong exchange (a ghost or a particle lost or doubled at a
# processor boundary) moves a force by order one
TOL = 1e-10


def allrun(variant, args, dict_n=None, wrong=False):
    """LC1 (and paperCases beside it) under WORK/paperCaseParallel-variant;
    run its Allrun -test with args; return (case, returncode, output)."""
    root = os.path.join(fc.WORK, "paperCaseParallel-" + variant)
    case = os.path.join(root, "LC1")
    fc.copy_tutorial(os.path.join(TUTORIALS, "LC1"), case)
    fc.copy_tutorial(os.path.join(TUTORIALS, "paperCases"), os.path.join(root, "paperCases"))
    if dict_n:
        fc.write(case, "system/decomposeParDict", "numberOfSubdomains 4;\nmethod simple;\n"
                 "coeffs { n (%d %d %d); }\n" % dict_n)
    env = dict(os.environ, IBMDEM_PROJECT_DIR=fc.PROJECT,
               OMPI_MCA_rmaps_base_oversubscribe="1")
    if wrong:
        # the bed copied as settled, on the bed's mesh
        script = os.path.join(root, "paperCases", "paperCase")
        text = open(script).read()
        with open(script, "w") as f:
            f.write(text.replace('run(["demFoam", "-relocate"', 'print(["demFoam", "-relocate"'))
    proc = subprocess.run(["./Allrun", "-test"] + args, cwd=case, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(case, "log.test"), "w") as f:
        f.write(proc.stdout)
    return case, proc.returncode, proc.stdout


def n_particles(case, time_name="0"):
    """The number of particles of the case's cloud at a time (0 without one)."""
    if not os.path.exists(os.path.join(case, time_name, "lagrangian", "particles", "d")):
        return 0
    return len(ic.read_cloud_field(case, time_name, "d"))


def largest(values):
    return max([abs(c) for v in values for c in (v if isinstance(v, (list, tuple)) else [v])]
               + [1e-300])


def main():
    check = fc.Check("paper case on 4 ranks")
    wrong = sys.argv[1:] == ["--wrong", "unrelocated"]
    serial, rc, out = allrun("serial", [])
    check.that(rc == 0, "serial: Allrun -test runs%s" % ("" if rc == 0 else "\n" + out[-1500:]))
    if rc:
        check.done()
    t = fc.latest_time(serial)
    U0, P0 = fc.read_internal(serial, t, "U"), ic.cloud_state(serial, t)
    n0 = n_particles(os.path.join(serial, "bed"))
    for variant, args, dict_n in (("x4", ["-parallel", "4"], None),
                                  ("xz", ["-parallel", "4"], (2, 1, 2))):
        case, rc, out = allrun(variant, args, dict_n, wrong)
        split = "n (%d %d %d)" % (dict_n or (4, 1, 1))
        check.that(rc == 0, "%s: Allrun -test -parallel 4 runs%s"
                   % (split, "" if rc == 0 else "\n" + out[-1500:]))
        if rc:
            continue
        sizes = [n_particles(p) for p in sorted(glob.glob(os.path.join(case, "processor*")))]
        check.that(sum(sizes) == n0 and sum(s > 0 for s in sizes) > 1,
                   "%s: the bed's %d particles on the processors at time 0: %s"
                   % (split, n0, sizes))
        tp = fc.latest_time(case)
        U, P = fc.read_internal(case, tp, "U"), ic.cloud_state(case, tp)
        check.that(tp == t, "%s: ends at the serial run's time %s (%s)" % (split, t, tp))
        dU = max(abs(a - b) for u, v in zip(U, U0) for a, b in zip(u, v)) / largest(U0)
        check.that(len(U) == len(U0) and dU <= TOL,
                   "%s: U equals the serial run's to %.2e (tolerance %g)" % (split, dU, TOL))
        check.that(sorted(P) == sorted(P0), "%s: %d of the serial run's %d particles"
                   % (split, len(set(P) & set(P0)), len(P0)))
        for k, what in enumerate(("centre", "U", "omega", "hydroForce")):
            ref = [P0[i][k] for i in sorted(P0) if i in P]
            got = [P[i][k] for i in sorted(P0) if i in P]
            d = max([abs(a - b) for u, v in zip(got, ref) for a, b in zip(u, v)] + [0.0])
            d /= largest(ref) if what != "centre" else 1.0
            check.that(d <= TOL, "%s: particle %s equal to the serial run's to %.2e%s"
                       % (split, what, d, " D" if what == "centre" else ""))
    check.done()


if __name__ == "__main__":
    main()
