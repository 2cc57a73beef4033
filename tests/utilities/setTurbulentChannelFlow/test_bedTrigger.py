# SPDX-License-Identifier: GPL-3.0-or-later
"""setTurbulentChannelFlow -bed h: the turbulent-like initial field over a
sediment bed (TO1's spin-up) is the bed-free field of a channel as high as
the fluid above the bed, shifted up by h, and zero in the bed.

For an open (slip top) and a closed (wall top) channel: case A is the
bed-free channel of height 1 (32 x 8 x 16 cells on 4 x 1 x 2), case B the
same with a bed of h = 0.5 below it (4 more cell layers) and the flow rate
that gives the same bulk velocity above the bed (Ubar = 1/1.5 over the
whole height).  Checks:
  * B's cells in the bed (y < h) are exactly zero;
  * B's cells above the bed equal A's cells h lower to 1e-12 of max |U|
    (the law of the wall, the streaks and the divergence-free vortices all
    take the bed's top as the bottom wall, and their amplitudes the bulk
    velocity above the bed);
  * B's mean U_x over the whole box is its Ubar (to 1e-12);
  * a bed below 0 or above 0.9 of the height stops with a FatalError that
    names the option, its value and the range, and writes nothing
    (fc.run_refused).

Deliberately wrong input (must make the test fail):
  --wrong amplitude  B run with -vortices 0.12: the field above the bed
                     differs from A's.
  --wrong bed        the second bad bed is 1.2, within the range: the run
                     writes 0/U and exits 0.
"""
import re

from testlib import channelcase as cc
from testlib import foamcase as fc

N, L, BED = (32, 8, 16), (4.0, 1.0, 2.0), 0.5


def case(name, top, bed):
    n = (N[0], N[1] + int(round(bed * N[1] / L[1])), N[2])
    Ly = L[1] + bed
    return fc.channel_case(name, n, (L[0], Ly, L[2]), top=top, nu=cc.NU, Ubar=L[1] / Ly,
                           viscous="explicit", operators="cartesian"), n


def main():
    args, check = cc.start("bedTrigger", ["amplitude", "bed"])
    for top in ("slip", "wall"):
        a, nA = case("bedTrigger-%s-free" % top, top, 0.0)
        fc.run(a, ["setTurbulentChannelFlow"], "setTurbulentChannelFlow")
        b, nB = case("bedTrigger-%s-onBed" % top, top, BED)
        extra = ["-vortices", "0.12"] if args.wrong == "amplitude" else []
        proc = fc.run(b, ["setTurbulentChannelFlow", "-bed", "%g" % BED] + extra,
                      "setTurbulentChannelFlow")
        check.that("over a bed of height 0.5" in proc.stdout,
                   "%s top: the log states the bed's height" % top)
        UA = fc.read_internal(a, "0", "U")
        UB = fc.read_internal(b, "0", "U")
        nx, nz, shift = nA[0], nA[2], nB[1] - nA[1]
        scale = max(abs(c) for u in UA for c in u)
        bedCells = [UB[i + nx * (j + nB[1] * k)] for k in range(nz) for j in range(shift)
                    for i in range(nx)]
        check.that(all(c == 0 for u in bedCells for c in u),
                   "%s top: U is zero in the bed's %d cells" % (top, len(bedCells)))
        dev = max(abs(UB[i + nx * (j + shift + nB[1] * k)][c] - UA[i + nx * (j + nA[1] * k)][c])
                  for k in range(nz) for j in range(nA[1]) for i in range(nx) for c in range(3))
        check.that(dev < 1e-12 * scale, "%s top: above the bed, U is the bed-free field shifted"
                   " up by the bed: max difference %.2e of max |U| %.3f" % (top, dev / scale, scale))
        mean = sum(u[0] for u in UB) / len(UB)
        ubar = L[1] / (L[1] + BED)
        check.that(abs(mean - ubar) < 1e-12, "%s top: mean U_x %.15f = Ubar %.15f"
                   % (top, mean, ubar))
    for bad in ("-0.1", "1.2" if args.wrong == "bed" else "1.4"):
        msg = fc.run_refused(check, "-bed %s" % bad, b, ["setTurbulentChannelFlow", "-bed", bad],
                             ["option -bed", bad, "must lie in [0, ", "0.9 of the height"],
                             log="setTurbulentChannelFlow-bad")
        top = re.search(r"\[0, ([0-9.eE+-]+)\]", msg)
        check.that(top and abs(float(top.group(1)) - 0.9 * (L[1] + BED)) < 1e-12,
                   "-bed %s: the range's top is 0.9 of the height, %g (%s)"
                   % (bad, 0.9 * (L[1] + BED), top.group(1) if top else "-"))
    check.done()


if __name__ == "__main__":
    main()
