# SPDX-License-Identifier: GPL-3.0-or-later
"""A DEM run stopped at a write time and restarted continues identically.

300 spheres settle (many contacts, events inside substeps, limited
dashpots, periodic wraps); one run goes straight through, the other stops
half way and restarts from its last written time.  The states at the end
are identical to the last bit, although the case writes ascii with only 6
digits (the state is written at full precision), and both runs stop at
the same step on the settle criterion (its armed flag is part of the
state).  The cloud is readable by foamToVTK.
"""
import os
import re

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

L = (6.0, 16.0, 6.0)


def case(name, endTime):
    init = """initialParticles
{
    type random;
    randomCoeffs { nParticles 300; diameters (1.0 0.8); boxMin (0 0 0); boxMax (6 16 6);
                   seed 7; }
}
settle { kineticEnergyRatio 1e-3; }
"""
    props = dc.properties("forceRange 0.1; knByWeight 17000; epsD 0.3; muC 0.4;", init,
                          rhoP=2.5, rhoF=1.0, g=(0, -1.0, 0), buoyancy="yes")
    c = dc.case(name, (6, 16, 6), L, props, endTime, 0.05, writeInterval=4.0)
    path = os.path.join(c, "system/controlDict")
    with open(path) as f:
        text = f.read().replace("writePrecision 17", "writePrecision 6")
    with open(path, "w") as f:
        f.write(text)
    return c


def files(c, t):
    d = os.path.join(c, t, "lagrangian", "particles")
    out = {}
    for name in sorted(os.listdir(d)):
        with open(os.path.join(d, name)) as f:
            out[name] = f.read().split("\n", 16)[-1]   # without the header
    return out


def main():
    check = fc.Check("restart")
    whole = case("restart-whole", 40.0)
    fc.run(whole, ["demFoam"], "demFoam")

    split = case("restart-split", 8.0)
    fc.run(split, ["demFoam"], "demFoam")
    path = os.path.join(split, "system/controlDict")
    with open(path) as f:
        text = f.read().replace("endTime 8.0;", "endTime 40.0;")
    with open(path, "w") as f:
        f.write(text)
    fc.run(split, ["demFoam"], "demFoam.restart")

    tw, ts = fc.latest_time(whole), fc.latest_time(split)
    print("  whole run ends at %s, restarted run at %s" % (tw, ts))
    check.that(tw == ts and float(tw) < 40, "both stop on the settle criterion at the same"
               " time (%s, %s)" % (tw, ts))
    a, b = files(whole, "8"), files(split, "8")
    check.that(a == b, "the state at the restart time is the same")
    a, b = files(whole, tw), files(split, ts)
    same = [k for k in a if a[k] == b.get(k)]
    differ = [k for k in a if a[k] != b.get(k)]
    print("  identical at the end: %s; different: %s" % (same, differ))
    check.that(not differ and "centre" in same and "U" in same,
               "every state field identical at the end")

    proc = fc.run(split, ["foamToVTK", "-latestTime"], "foamToVTK")
    vtk = os.path.join(split, "VTK")
    found = [os.path.join(r, f) for r, _, fs in os.walk(vtk) for f in fs
             if "particles" in r or "particles" in f]
    # The cloud's data file, not the .series index (listing order varies)
    data = sorted(f for f in found if f.endswith((".vtp", ".vtk")))
    text = open(data[0], errors="replace").read() if data else ""
    points = re.findall(r"NumberOfPoints=['\"](\d+)['\"]", text)
    names = set(re.findall(r"Name=['\"](\w+)['\"]", text))
    print("  VTK cloud: points %s, arrays %s" % (points, sorted(names)))
    check.that(proc.returncode == 0 and points == ["300"] and {"omega", "U", "d"} <= names,
               "foamToVTK writes the cloud's 300 particles with their fields (%s)"
               % [os.path.relpath(f, split) for f in found])
    check.done()


if __name__ == "__main__":
    main()
