# SPDX-License-Identifier: GPL-3.0-or-later
"""2D Taylor-Green vortex decay in a periodic box [0, 2 pi]^2.

Exact solution: u = sin x cos y F, v = -cos x sin y F, p = (cos 2x + cos 2y)/4 F^2,
F = exp(-2 nu t).  Spatial order from 16/32/64 cells at a small time step
(error against the exact solution); temporal order from three time steps on a
fixed 32^2 mesh (error against a run with a 16 times smaller step, which
isolates the time discretisation error).  Both viscous schemes.
"""
import math

from testlib import foamcase as fc

NU, T = 0.05, 1.0
L = 2 * math.pi


def solve(N, dt, viscous, tag, p_solver="PCG", u_solver="PCG", operators="generic"):
    n, Ls = (N, N, 1), (L, L, L / N)
    patches = fc.periodic_box_patches()
    case = fc.new_case("taylorGreen-%s-%s%s-%s-%s" % (viscous, p_solver, u_solver, operators, tag))
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, Ls, patches))
    fc.write(case, "system/controlDict", fc.control_dict(T, dt))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution(viscous, p_solver=p_solver, u_solver=u_solver,
                                                       operators=operators))
    fc.constant_dicts(case, NU, ("gradP", (0, 0, 0)))
    xc = fc.cell_centres(n, Ls)
    U0 = [(math.sin(x) * math.cos(y), -math.cos(x) * math.sin(y), 0) for x, y, _ in xc]
    p0 = [(math.cos(2 * x) + math.cos(2 * y)) / 4 for x, y, _ in xc]
    fc.write_fields(case, patches, U=fc.vector_list(U0))
    cls, body = fc.field_file("[0 2 -2 0 0 0 0]", fc.scalar_list(p0), patches, "scalar")
    fc.write(case, "0/p", body, cls)
    fc.run(case, ["blockMesh"], "blockMesh")
    proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    U = fc.read_internal(case, fc.latest_time(case), "U")
    return U, U0, proc.wall


def flat(U):
    return [c for v in U for c in v[:2]]


def temporal_orders(viscous, **solver):
    """Observed orders in time on the fixed 32^2 mesh (differences to a run
    with a 16 times smaller step) for dt = 0.2, 0.1, 0.05; solver: the
    p_solver, u_solver and operators of solve()."""
    dts = (0.2, 0.1, 0.05)
    ref, _, _ = solve(32, dts[-1] / 16, viscous, "ref", **solver)
    terrs = []
    for dt in dts:
        U, _, wall = solve(32, dt, viscous, "dt%g" % dt, **solver)
        terrs.append(fc.l2_relative(flat(U), flat(ref)))
        print("  %s N=32 dt=%g: L2 difference to dt/16 run %.3e  wall %.1f s"
              % (viscous, dt, terrs[-1], wall))
    return fc.order(terrs)


def main():
    check = fc.Check("taylorGreen")
    F = math.exp(-2 * NU * T)
    for viscous in ("crankNicolson", "explicit"):
        errs = []
        for N in (16, 32, 64):
            U, U0, wall = solve(N, 0.005, viscous, "N%d" % N)
            err = fc.l2_relative(flat(U), [F * c for c in flat(U0)])
            errs.append(err)
            print("  %s N=%d dt=0.005: L2 error %.3e  wall %.1f s" % (viscous, N, err, wall))
        p = fc.order(errs)
        check.that(all(1.8 <= q <= 2.2 for q in p),
                   "%s: spatial orders %s within [1.8, 2.2]" % (viscous, ["%.2f" % q for q in p]))
        q = temporal_orders(viscous)
        check.that(all(x >= 1.9 for x in q),
                   "%s: temporal orders %s at least 1.9" % (viscous, ["%.2f" % x for x in q]))
    check.done()


if __name__ == "__main__":
    main()
