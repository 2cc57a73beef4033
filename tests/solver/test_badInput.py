"""Bad input stops ibmDemFoam with a FatalError that names the keyword and
the allowed values or range, and leaves the case's files as they were."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import foamcase as fc


def edit(case, rel, old, new):
    path = os.path.join(case, rel)
    with open(path) as f:
        text = f.read()
    assert old in text, (rel, old)
    with open(path, "w") as f:
        f.write(text.replace(old, new))


CASES = [
    # (name, file, old text, new text, words the message must contain)
    ("maxCo", "system/controlDict", "runTimeModifiable false;",
     "runTimeModifiable false; adjustTimeStep yes; maxCo -1;", ["maxCo", "allowed range", "(0, 1.7]"]),
    ("maxDi", "system/fvSolution", "viscousScheme crankNicolson", "viscousScheme explicit", None),
    ("viscousScheme", "system/fvSolution", "viscousScheme crankNicolson",
     "viscousScheme implicit", ["implicit", "crankNicolson", "explicit"]),
    ("nu", "constant/transportProperties", "1.0;", "-1;", ["nu", "allowed range"]),
    ("drivingType", "constant/drivingForceProperties", "type constantFlowRate;",
     "type constantFlow;", ["constantFlow", "constantFlowRate", "constantPressureGradient"]),
    ("Ubar", "constant/drivingForceProperties", "Ubar 1.0;", "", ["Ubar"]),
    ("direction", "constant/drivingForceProperties", "direction (1 0 0);",
     "direction (0 0 0);", ["direction", "zero vector"]),
    ("RK3", "system/fvSolution", "RK3 {", "rk3 {", ["RK3"]),
    ("operators", "system/fvSolution", "operators generic;", "operators fast;",
     ["fast", "generic", "cartesian"]),
    ("noOperators", "system/fvSolution", "operators generic;", "", ["operators", "RK3"]),
]


def main():
    check = fc.Check("badInput")
    for name, rel, old, new, words in CASES:
        case = fc.channel_case("badInput-" + name, (4, 8, 4), (1.0, 2.0, 1.0), endTime=0.02)
        edit(case, rel, old, new)
        if name == "maxDi":
            edit(case, "system/controlDict", "runTimeModifiable false;",
                 "runTimeModifiable false; maxDi 0.9;")
            words = ["maxDi", "allowed range", "(0, 0.6]"]
        before = sorted(os.listdir(os.path.join(case, "0")))
        proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam", check=False)
        out = proc.stdout
        fatal = re.search(r"FOAM FATAL (IO )?ERROR", out) is not None
        missing = [w for w in words if w not in out]
        check.that(proc.returncode != 0 and fatal and not missing,
                   "%s: FatalError naming %s%s" % (name, words,
                                                   " (missing %s)" % missing if missing else ""))
        after = sorted(os.listdir(os.path.join(case, "0")))
        check.that(before == after and not os.path.exists(os.path.join(case, "0.01")),
                   "%s: nothing written or removed" % name)
    check.done()


if __name__ == "__main__":
    main()
