# SPDX-License-Identifier: GPL-3.0-or-later
"""Serial and 2-rank runs of the same settle give the same particles, to the
last bit, and no particle is lost.

400 spheres placed at random fall into a bed.  Split in x the processors
exchange ghosts across the processor and periodic boundaries; split in y
the falling particles migrate from the upper to the lower processor.
Split in four along x (boxes 2 D wide, the ghost reach 1.2 D) each processor
talks to its two neighbours only (neighbourExchange), not to the one across.
After reconstructPar every field of every particle (sorted by id) equals
the serial run exactly.  Both then restart from their last time (the
2-rank run from its decomposed state) and stay identical.  Serial runs with
each contact kernel this CPU has besides its widest (the default) equal the
serial run exactly too: 'vectorise no' (the scalar contact loop for every
pair) always, 'vectorise avx2' (four lanes) where the CPU has AVX-512 too.
The output names the kernels exercised: on a CPU without AVX-512 the
AVX-512 kernel is not checked.
"""
import os

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

L, N, T = (8.0, 16.0, 8.0), 400, 8.0


def case(name, decompose=None, extra=""):
    init = """initialParticles
{
    type random;
    randomCoeffs { nParticles %d; diameters (1.0 0.8); seed 3; }
}
""" % N
    props = dc.properties("forceRange 0.1; knByWeight 17000; epsD 0.3; muC 0.4;", init,
                          rhoP=2.5, rhoF=1.0, g=(0, -1.0, 0), buoyancy="yes", extra=extra)
    return dc.case(name, (8, 16, 8), L, props, T, 0.05, writeInterval=T, decompose=decompose)


def extend(c, endTime):
    path = os.path.join(c, "system/controlDict")
    with open(path) as f:
        text = f.read().replace("endTime %r;" % T, "endTime %r;" % endTime)
    with open(path, "w") as f:
        f.write(text)


def count(c, proc, t):
    return len(dc.read_field(os.path.join(c, "processor%d" % proc), t, "id"))


def main():
    check = fc.Check("parallel")
    serial = case("parallel-serial")
    fc.run(serial, ["demFoam"], "demFoam")
    ref = dc.state(serial, fc.latest_time(serial))
    check.that(len(ref) == N, "serial: %d particles" % len(ref))

    widest = dc.widest_kernel()
    kernels = ["no"] + (["avx2"] if widest == "avx512" else [])
    print("  kernels exercised: the default run uses %s (the widest of this CPU), compared"
          " with %s%s" % (widest, ", ".join(kernels),
                          "" if widest == "avx512" else "; no AVX-512 here, so the AVX-512"
                          " kernel is not checked"))
    for k in kernels:
        other = case("parallel-vectorise-" + k, extra="vectorise %s;" % k)
        fc.run(other, ["demFoam"], "demFoam")
        check.that(dc.state(other, fc.latest_time(other)) == ref,
                   "vectorise %s: identical to the serial run (vectorise %s)" % (k, widest))

    for parts in ((4, 1, 1), (2, 1, 1), (1, 2, 1)):
        tag = "%d%d%d" % parts
        c = case("parallel-" + tag, parts)
        fc.run(c, ["decomposePar"], "decomposePar")
        np = parts[0] * parts[1] * parts[2]
        fc.run(c, ["demFoam"], "demFoam", np=np)
        t = fc.latest_time(os.path.join(c, "processor0"))
        per = [count(c, p, t) for p in range(np)]
        fc.run(c, ["reconstructPar", "-latestTime"], "reconstructPar")
        got = dc.state(c, fc.latest_time(c))
        diff = [k for k in ("x", "U", "omega", "d", "fixed")
                if [p[k] for p in got] != [p[k] for p in ref]]
        worst = max(dc.norm(dc.sub(a["x"], b["x"])) for a, b in zip(got, ref)) if got else 1
        print("  %s: particles per processor at the end %s, largest position difference"
              " %.1e" % (tag, per, worst))
        check.that(sum(per) == N and len(got) == N, "%s: no particle lost (%d)" % (tag, sum(per)))
        check.that(not diff, "%s: identical to the serial run%s"
                   % (tag, " (differ: %s)" % diff if diff else ""))
        if parts[1] == 2:
            check.that(per[0] > 0.9 * N, "%s: particles migrated to the lower processor (%d)"
                       % (tag, per[0]))

    # Restart both from their last written time
    extend(serial, 2 * T)
    fc.run(serial, ["demFoam"], "demFoam.restart")
    extend(c, 2 * T)
    fc.run(c, ["demFoam"], "demFoam.restart", np=2)
    fc.run(c, ["reconstructPar", "-latestTime"], "reconstructPar.restart")
    a = dc.state(serial, fc.latest_time(serial))
    b = dc.state(c, fc.latest_time(c))
    check.that(fc.latest_time(c) == fc.latest_time(serial) == "16" and a == b,
               "restarted serial and 2-rank runs identical at t = %s" % fc.latest_time(c))
    check.done()


if __name__ == "__main__":
    main()
