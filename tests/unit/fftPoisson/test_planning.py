#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The FFTW plan choice, system/fvSolution FFT { planning estimate | measure; }.

A closed channel (32 x 16 x 16 cells, cartesian operators, FFT solves)
from a perturbed field, 40 steps with a write at half time:
- planning measure writes FFTW's wisdom (constant/fftwWisdom, and
  processor<N>/constant/fftwWisdom on 2 ranks); the run resumed from its
  half-time write reads it back and ends with the uninterrupted run's U and
  p to the bit, serial and on 2 ranks split in y (the slab path) and in x
  (the pencil path) (without the wisdom the restart may time other plans:
  round-off differences);
- measure (serial, and on 2 ranks) agrees with the serial estimate run to
  round-off (1e-12 relative): plans differ in the order of their sums only;
- an unknown value (planning fast) or keyword (plan measure) stops with a
  FatalError naming the dictionary, the keyword and the allowed values,
  before anything is written.
"""
import os
import shutil

from testlib import foamcase as fc  # noqa: E402

n, L = (32, 16, 16), (2.0, 1.0, 1.0)


def case(name, planning, parts=None):
    c = fc.channel_case(name, n, L, nu=0.01, endTime=0.2, deltaT=0.005, writeInterval=0.1,
                        p_tol=1e-13, p_solver="FFT", operators="cartesian",
                        U0=fc.perturbed_channel_flow(L[1], L[0], L[2]),
                        decomposition=("simple", parts) if parts else None)
    with open(os.path.join(c, "system/fvSolution"), "a") as f:
        f.write("\nFFT { %s }\n" % planning)
    if parts:
        fc.run(c, ["decomposePar"], "decomposePar")
    return c


def fields(c, t, np):
    if np > 1:
        fc.run(c, ["reconstructPar", "-time", t], "reconstructPar-" + t)
    return fc.read_internal(c, t, "U"), fc.read_internal(c, t, "p")


def rel(a, b):
    fa = [x for v in a for x in (v if isinstance(v, tuple) else (v,))]
    fb = [x for v in b for x in (v if isinstance(v, tuple) else (v,))]
    return max(abs(x - y) for x, y in zip(fa, fb)) / max(abs(x) for x in fa)


def main():
    check = fc.Check("FFT planning")
    estimate = case("planning-estimate", "planning estimate;")
    fc.run(estimate, ["ibmDemFoam"], "ibmDemFoam")
    ref = fields(estimate, "0.2", 1)
    check.that(not os.path.exists(os.path.join(estimate, "constant/fftwWisdom")),
               "estimate: no wisdom written")

    for parts in (None, (1, 2, 1), (2, 1, 1)):
        np = 2 if parts else 1
        tag = "serial" if not parts else "2 ranks (%d %d %d)" % parts
        c = case("planning-measure-%s" % ("%d%d%d" % parts if parts else "1"),
                 "planning measure;", parts)
        fc.run(c, ["ibmDemFoam"], "ibmDemFoam", np=np)
        dirs = ["processor%d" % p for p in range(np)] if parts else ["."]
        wisdom = [os.path.join(c, d, "constant/fftwWisdom") for d in dirs]
        check.that(all(os.path.isfile(w) and os.path.getsize(w) > 0 for w in wisdom),
                   "%s: measure writes the wisdom %s" % (tag, ", ".join(
                       os.path.relpath(w, c) for w in wisdom)))
        whole = fields(c, "0.2", np)
        d = max(rel(whole[0], ref[0]), rel(whole[1], ref[1]))
        print("  %s: measure against estimate %.1e" % (tag, d))
        check.that(d < 1e-12, "%s: measure equals the serial estimate run to round-off"
                   " (%.1e < 1e-12)"
                   % (tag, d))
        # Resume from the half-time write (the wisdom stays)
        for d0 in dirs:
            shutil.rmtree(os.path.join(c, d0, "0.2"))
        if parts:
            shutil.rmtree(os.path.join(c, "0.2"))
        fc.run(c, ["ibmDemFoam"], "ibmDemFoam.restart", np=np)
        resumed = fields(c, "0.2", np)
        same = resumed[0] == whole[0] and resumed[1] == whole[1]
        check.that(same, "%s: the run resumed at t = 0.1 ends with the uninterrupted U and p"
                   " to the bit" % tag)

    for text, words in (("planning fast;", ["planning", "fast", "estimate", "measure", "FFT"]),
                        ("plan measure;", ["plan", "planning", "FFT"])):
        c = case("planning-bad", text)
        proc = fc.run(c, ["ibmDemFoam"], "ibmDemFoam", check=False)
        fatal = fc.fatal_error(proc.stdout)
        missing = [w for w in words if w not in fatal]
        written = [t for t in os.listdir(c) if t not in ("0", "constant", "system")
                   and not t.startswith("log.")]
        check.that(proc.returncode != 0 and not missing and not written,
                   "FFT { %s } stops with a FatalError naming %s, nothing written%s"
                   % (text, ", ".join(words), " (missing: %s)" % missing if missing else ""))
    check.done()


if __name__ == "__main__":
    main()
