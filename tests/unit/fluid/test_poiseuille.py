# SPDX-License-Identifier: GPL-3.0-or-later
"""Laminar channel flow from rest to steady state at constant flow rate.

Closed channel (walls at y = 0 and 2H) and open channel (wall at 0, free slip
at H), periodic in x and z.  Exact profile (plane
Poiseuille flow): u(y) = 3 Ub/(2 H^2) y (2H - y), driving gradient 3 nu Ub/H^2.
Checks: L2 error below 0.5% at 16 cells across H, observed order 1.8-2.2 over
8/16/32 cells, the driving gradient within 0.5% at 16 cells, and the L2
error with explicit viscous terms (closed channel, 16 cells).  Serial runs
only: tests/solvers/ibmDemFoam/test_parallel.py covers decomposed runs.
"""
import os

from testlib import foamcase as fc

H, NU, UB = 1.0, 1.0, 1.0


def solve(kind, m, viscous="crankNicolson", dt=0.02, endTime=8.0, p_solver="PCG",
          u_solver="PCG", operators="generic"):
    ny = 2 * m if kind == "closed" else m
    Ly = 2 * H if kind == "closed" else H
    n, L = (4, ny, 4), (1.0, Ly, 1.0)
    patches = fc.channel_patches(top="wall" if kind == "closed" else "slip")
    case = fc.new_case("poiseuille-%s-%s-%s%s-%s-%d" % (kind, viscous, p_solver, u_solver,
                                                       operators, m))
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(endTime, dt))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution(viscous, p_solver=p_solver, u_solver=u_solver,
                                                       operators=operators))
    fc.write(case, "constant/transportProperties", "nu [0 2 -1 0 0 0 0] %r;\n" % NU)
    fc.write(case, "constant/drivingForceProperties",
             "type constantFlowRate;\nconstantFlowRateCoeffs { direction (1 0 0); Ubar %r; }\n" % UB)
    fc.write_fields(case, patches)
    fc.run(case, ["blockMesh"], "blockMesh")
    proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    t = fc.latest_time(case)
    u = [v[0] for v in fc.read_internal(case, t, "U")]
    exact = [1.5 * UB / H ** 2 * c[1] * (2 * H - c[1]) for c in fc.cell_centres(n, L)]
    with open(os.path.join(case, "postProcessing/drivingForce/0/drivingForce.dat")) as f:
        gradP = float(f.readlines()[-1].split()[1])
    return fc.l2_relative(u, exact), gradP, proc.wall, u


def gradient_error(gradP):
    """Relative error of the driving gradient against 3 nu Ub / H^2."""
    return abs(gradP - 3 * NU * UB / H ** 2) / (3 * NU * UB / H ** 2)


def main():
    check = fc.Check("poiseuille")
    for kind in ("closed", "open"):
        errs = []
        for m in (8, 16, 32):
            err, gradP, wall, _ = solve(kind, m)
            errs.append(err)
            gerr = gradient_error(gradP)
            print("  %s channel, %d cells across H: L2 error %.3e, gradP error %.3e, "
                  "wall %.1f s" % (kind, m, err, gerr, wall))
            if m == 16:
                check.that(err < 5e-3, "%s: L2 error %.2e < 0.5%% at 16 cells" % (kind, err))
                check.that(gerr < 5e-3, "%s: driving gradient within 0.5%% of 3 nu Ub/H^2" % kind)
        p = fc.order(errs)
        check.that(all(1.8 <= q <= 2.2 for q in p),
                   "%s: observed orders %s within [1.8, 2.2]" % (kind, ["%.2f" % q for q in p]))
    err = solve("closed", 16, viscous="explicit", dt=0.001, endTime=8.0)[0]
    check.that(err < 5e-3, "closed, explicit viscous: L2 error %.2e < 0.5%%" % err)
    check.done()


if __name__ == "__main__":
    main()
