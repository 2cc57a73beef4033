#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The hard case, short: a bed of 36 spheres settled by demFoam (the paper's
contact parameters) at D/dx = 10, held fixed under the laminar channel flow of
LC1 (Re_b = 700 over the fluid height above the bed), 32 x 100 x 32 cells,
100 steps at CFL 0.5, serial and on 2 ranks (split in x): no divergence (the
largest |u| stays below 3 u_b, and the forcing residual stays bounded), the
flow rate held to 1e-10, the velocity left in the cells inside the spheres
below 1% of u_b on average (tests/results/fixed-bed.json: the full run of
1000 steps), and the 2-rank run equal to the serial one to 1e-10."""
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

n = (32, 100, 32)


def main():
    chk = fc.Check("fixed bed")
    case, info, L = ic.fixed_bed_case("ibmFixedBed", n, 1.0, 36, steps=100,
                                      decomposition=(2, 1, 1))
    print("  bed:", info)
    chk.that(info["particles"] == 36 and 2.5 < info["bed height / D"] < 6,
             "36 spheres settled, bed height %.2f D" % info["bed height / D"])
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    t = fc.latest_time(case)
    U = fc.read_internal(case, t, "U")
    umax = max(max(abs(c) for c in u) for u in U)
    ub = [float(l.split()[4]) for l in open(os.path.join(
        case, "postProcessing", "drivingForce", "0", "drivingForce.dat")) if l[0] != "#"]
    res = ic.drag_history(case)
    chk.that(len(ub) == 100 and umax < 3.0, "100 steps, max |u| = %.3g u_b" % umax)
    dev = max(abs(u / info["Ubar (whole box)"] - 1) for u in ub)
    chk.that(dev < 1e-10, "flow rate held to %.2g" % dev)
    chk.that(max(res) < 0.2, "forcing residual at most %.3g u_b" % max(res))
    mean, largest, cells = ic.inner_velocity(case, t, n, L)
    chk.that(mean < 0.01, "velocity inside the spheres: mean %.3g u_b, largest %.3g (%d cells)"
             % (mean, largest, cells))

    fc.run(case, ["decomposePar", "-force", "-time", "0"], "decomposePar")
    out = fc.run(case, ["ibmDemFoam"], "ibmDemFoam-np2", np=2).stdout
    steps = out.count("\nTime = ")
    chk.that(os.path.isdir(os.path.join(case, "processor0", t)) and steps == 100,
             "2 ranks ran the 100 steps to t = %s (%d)" % (t, steps))
    os.rename(os.path.join(case, t), os.path.join(case, "serial-" + t))
    fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
    U2 = fc.read_internal(case, t, "U")
    d = max(abs(a - b) for u, v in zip(U, U2) for a, b in zip(u, v)) / umax
    chk.that(len(U2) == len(U) and d < 1e-10, "2 ranks equal serial: |dU|/max|U| = %.2g" % d)
    chk.done()


if __name__ == "__main__":
    main()
