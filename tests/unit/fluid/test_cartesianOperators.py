# SPDX-License-Identifier: GPL-3.0-or-later
"""The (i,j,k) fast path (fvSolution RK3 { operators cartesian; }) against
the generic fvm/fvc path and the analytic references.

- Poiseuille (closed and open channel) and Taylor-Green with the cartesian
  operators meet the bounds and orders of test_poiseuille/test_taylorGreen:
  L2 error < 0.5% and driving gradient within 0.5% at 16 cells, spatial
  orders in [1.8, 2.2], the explicit viscous Poiseuille error, and the
  temporal orders of Taylor-Green (>= 1.9, both viscous schemes);
- a perturbed 3D channel (closed and open, Crank-Nicolson and explicit
  viscous terms) gives the same U, phi and p as the generic path with
  direct (FFT) solves to round-off (1e-10 relative);
- on 2 ranks, split in x, y and z, and on 4 split in y (two processors
  without a wall: the wall coefficients' first use once deadlocked there),
  the cartesian path equals its serial run to 1e-10;
- RK3 convection cubic: the same U, phi and p as the generic path with
  div(phi,U) Gauss cubic (closed and open channel, explicit viscous terms)
  to 1e-10; fourthOrder on 2 ranks split in x, y or z equals its serial
  run;
- Couette flow (top wall moving, fixedValue): the discrete solution is the
  exact linear profile u = U_w y/H, reached to 1e-10 with either path (the
  wall's boundary source of the implicit viscous operator).
"""
import math
import os

from testlib import foamcase as fc
import test_poiseuille as pois
import test_taylorGreen as tg

N3, L3 = (16, 16, 8), (2.0, 2.0, 1.0)


def fields(case):
    t = fc.latest_time(case)
    return {f: fc.read_internal(case, t, f) for f in ("U", "p", "phi")}


def flat(values):
    out = []
    for v in values:
        out.extend(v if isinstance(v, (list, tuple)) else [v])
    return out


def rel_diff(a, b):
    a, b = flat(a), flat(b)
    if len(a) != len(b):
        return math.inf
    scale = max(max(abs(x) for x in b), 1e-300)
    return max(abs(x - y) for x, y in zip(a, b)) / scale


def channel(name, top, viscous, operators, parts=None, u_solver="PCG", convection="linear"):
    kw = dict(top=top, nu=0.01, endTime=0.2, deltaT=0.01, viscous=viscous, p_tol=1e-14,
              p_solver="FFT", u_solver=u_solver, operators=operators,
              U0=fc.perturbed_channel_flow(L3[1], L3[0], L3[2]))
    if parts:
        kw["decomposition"] = ("simple", parts)
    case = fc.channel_case(name, N3, L3, **kw)
    if convection == "cubic" and operators == "generic":
        fc.write(case, "system/fvSchemes", fc.FV_SCHEMES.replace(
            "div(phi,U) Gauss linear;", "div(phi,U) Gauss cubic;"))
    elif operators == "cartesian":
        # written even for linear: the library's default is fourthOrder
        path = os.path.join(case, "system", "fvSolution")
        text = open(path).read()
        with open(path, "w") as f:
            f.write(text.replace("operators cartesian;",
                                 "operators cartesian; convection %s;" % convection))
    if parts:
        fc.run(case, ["decomposePar"], "decomposePar")
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam", np=parts[0] * parts[1] * parts[2])
        fc.run(case, ["reconstructPar", "-latestTime"], "reconstructPar")
    else:
        fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    return case


def couette(operators):
    n, L = (4, 16, 4), (1.0, 1.0, 1.0)
    patches = fc.channel_patches()
    case = fc.new_case("cartesianOps-couette-" + operators)
    fc.write(case, "system/blockMeshDict", fc.block_mesh_dict(n, L, patches))
    fc.write(case, "system/controlDict", fc.control_dict(3.0, 0.01))
    fc.write(case, "system/fvSchemes", fc.FV_SCHEMES)
    fc.write(case, "system/fvSolution", fc.fv_solution(p_solver="FFT", u_solver="FFT",
                                                       operators=operators))
    fc.constant_dicts(case, 1.0, ("gradP", (0, 0, 0)))
    fc.write_fields(case, patches)
    path = os.path.join(case, "0", "U")
    with open(path) as f:
        text = f.read()
    assert "top { type noSlip; }" in text
    with open(path, "w") as f:
        f.write(text.replace("top { type noSlip; }",
                             "top { type fixedValue; value uniform (1 0 0); }"))
    fc.run(case, ["blockMesh"], "blockMesh")
    fc.run(case, ["ibmDemFoam"], "ibmDemFoam")
    U = fc.read_internal(case, fc.latest_time(case), "U")
    exact = [(c[1], 0.0, 0.0) for c in fc.cell_centres(n, L)]
    if len(U) != len(exact):
        return math.inf
    return max(abs(a - b) for u, e in zip(U, exact) for a, b in zip(u, e))


def main():
    check = fc.Check("cartesianOperators")

    for operators in ("generic", "cartesian"):
        err = couette(operators)
        print("  Couette flow, %s operators: max |u - U_w y/H| = %.1e" % (operators, err))
        check.that(err < 1e-10, "Couette, %s: the exact linear profile to 1e-10" % operators)

    for kind in ("closed", "open"):
        runs = [pois.solve(kind, m, operators="cartesian") for m in (8, 16, 32)]
        errs = [r[0] for r in runs]
        order = fc.order(errs)
        gerr = pois.gradient_error(runs[1][1])
        print("  Poiseuille %s, cartesian: L2 errors %s, orders %s, gradP error %.2e at 16"
              " cells" % (kind, ["%.3e" % e for e in errs], ["%.2f" % q for q in order], gerr))
        check.that(errs[1] < 5e-3, "Poiseuille %s: L2 error < 0.5%% at 16 cells" % kind)
        check.that(gerr < 5e-3, "Poiseuille %s: driving gradient within 0.5%% of 3 nu Ub/H^2"
                   % kind)
        check.that(all(1.8 <= q <= 2.2 for q in order),
                   "Poiseuille %s: order within [1.8, 2.2]" % kind)
    err = pois.solve("closed", 16, viscous="explicit", dt=0.001, operators="cartesian")[0]
    check.that(err < 5e-3, "Poiseuille closed, explicit viscous, cartesian: L2 error %.2e < 0.5%%"
               % err)

    F = math.exp(-2 * tg.NU * tg.T)
    for viscous in ("crankNicolson", "explicit"):
        errs = []
        for N in (16, 32, 64):
            U, U0, _ = tg.solve(N, 0.005, viscous, "N%d" % N, operators="cartesian")
            errs.append(fc.l2_relative(tg.flat(U), [F * c for c in tg.flat(U0)]))
        order = fc.order(errs)
        print("  Taylor-Green %s, cartesian: L2 errors %s, orders %s" % (
            viscous, ["%.3e" % e for e in errs], ["%.2f" % q for q in order]))
        check.that(all(1.8 <= q <= 2.2 for q in order),
                   "Taylor-Green %s: spatial order within [1.8, 2.2]" % viscous)
        q = tg.temporal_orders(viscous, operators="cartesian")
        check.that(all(x >= 1.9 for x in q), "Taylor-Green %s: temporal orders %s at least 1.9"
                   % (viscous, ["%.2f" % x for x in q]))

    for top in ("wall", "slip"):
        for viscous in ("crankNicolson", "explicit"):
            tag = "%s-%s" % (top, viscous)
            gen = fields(channel("cartesianOps-generic-" + tag, top, viscous, "generic",
                                 u_solver="FFT"))
            cart = fields(channel("cartesianOps-cartesian-" + tag, top, viscous, "cartesian"))
            d = {f: rel_diff(cart[f], gen[f]) for f in ("U", "phi", "p")}
            print("  3D channel %s: cartesian vs generic, relative max difference U %.1e "
                  "phi %.1e p %.1e" % (tag, d["U"], d["phi"], d["p"]))
            check.that(max(d.values()) < 1e-10,
                       "3D channel %s: cartesian equals generic to 1e-10" % tag)
            if viscous == "crankNicolson":
                for parts in ((2, 1, 1), (1, 2, 1), (1, 1, 2), (1, 4, 1)):
                    par = fields(channel("cartesianOps-np2-%s-%d%d%d" % ((tag,) + parts), top,
                                         viscous, "cartesian", parts))
                    dp = max(rel_diff(par[f], cart[f]) for f in ("U", "phi", "p"))
                    np = parts[0] * parts[1] * parts[2]
                    print("  3D channel %s on %d ranks (%d %d %d): relative max difference "
                          "to serial %.1e" % ((tag, np) + parts + (dp,)))
                    check.that(dp < 1e-10, "3D channel %s, %d ranks %d%d%d: equals serial to 1e-10"
                               % ((tag, np) + parts))

    # RK3 convection cubic: the face values of Gauss cubic (walls: linear)
    for top in ("wall", "slip"):
        tag = "%s-explicit-cubic" % top
        gen = fields(channel("cartesianOps-generic-" + tag, top, "explicit", "generic",
                             u_solver="FFT", convection="cubic"))
        cart = fields(channel("cartesianOps-cartesian-" + tag, top, "explicit", "cartesian",
                              convection="cubic"))
        lin = fields(channel("cartesianOps-cartesian-%s-explicit" % top, top, "explicit",
                             "cartesian"))
        d = {f: rel_diff(cart[f], gen[f]) for f in ("U", "phi", "p")}
        dl = rel_diff(cart["U"], lin["U"])
        print("  3D channel %s: cartesian vs generic Gauss cubic, relative max difference "
              "U %.1e phi %.1e p %.1e; U differs from linear by %.1e" % (
                  tag, d["U"], d["phi"], d["p"], dl))
        check.that(max(d.values()) < 1e-10 and dl > 1e-6,
                   "3D channel %s: cartesian cubic equals generic Gauss cubic to 1e-10" % tag)
    # RK3 convection fourthOrder (no generic counterpart): on 2 ranks its
    # serial run, and neither linear nor cubic
    tag = "wall-explicit-fourthOrder"
    four = fields(channel("cartesianOps-cartesian-" + tag, "wall", "explicit", "cartesian",
                          convection="fourthOrder"))
    cub = fields(channel("cartesianOps-cartesian-wall-explicit-cubic", "wall", "explicit",
                         "cartesian", convection="cubic"))
    dc = rel_diff(four["U"], cub["U"])
    check.that(dc > 1e-6, "3D channel %s: differs from cubic (%.1e)" % (tag, dc))
    for parts in ((2, 1, 1), (1, 2, 1), (1, 1, 2)):
        par = fields(channel("cartesianOps-np2-%s-%d%d%d" % ((tag,) + parts), "wall",
                             "explicit", "cartesian", parts, convection="fourthOrder"))
        dp = max(rel_diff(par[f], four[f]) for f in ("U", "phi", "p"))
        print("  3D channel %s on 2 ranks (%d %d %d): relative max difference to "
              "serial %.1e" % ((tag,) + parts + (dp,)))
        check.that(dp < 1e-10, "3D channel %s, 2 ranks %d%d%d: equals serial to 1e-10"
                   % ((tag,) + parts))
    check.done()


if __name__ == "__main__":
    main()
