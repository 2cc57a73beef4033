# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input stops ibmDemFoam with a FatalError that names the keyword and
the allowed values or range, and leaves the case's files as they were.

The words are searched in the FatalError's own text (fc.fatal_error), and
the cases are numbered so that their path holds none of them.  Every file of
the case is compared before and after the run (but the run's log)."""
import os
import re

from testlib import foamcase as fc


def edit(case, rel, old, new):
    path = os.path.join(case, rel)
    with open(path) as f:
        text = f.read()
    assert old in text, (rel, old)
    with open(path, "w") as f:
        f.write(text.replace(old, new))


CASES = [
    # (what, file, old text, new text, words the FatalError's own text must contain)
    ("maxCo", "system/controlDict", "runTimeModifiable false;",
     "runTimeModifiable false; adjustTimeStep yes; maxCo -1;", ["maxCo", "allowed range", "(0, 1.7]"]),
    # a time step driven below minDeltaT: the run stops as diverged (here at
    # once; tutorials/ibmDemFoam/TO1/README.md has a real divergence)
    ("minDeltaT", "system/controlDict", "runTimeModifiable false;",
     "runTimeModifiable false; adjustTimeStep yes; minDeltaT 1;",
     ["diverges", "minDeltaT", "virtualMass"]),
    ("maxDi", "system/fvSolution", "viscousScheme crankNicolson", "viscousScheme explicit", None),
    ("viscousScheme", "system/fvSolution", "viscousScheme crankNicolson",
     "viscousScheme implicit", ["viscousScheme", "implicit", "allowed values", "crankNicolson",
                                "explicit"]),
    ("no viscousScheme", "system/fvSolution", "viscousScheme crankNicolson;", "",
     ["viscousScheme", "is missing", "allowed values", "crankNicolson", "explicit"]),
    ("nu", "constant/transportProperties", "1.0;", "-1;", ["nu", "allowed range"]),
    ("driving type", "constant/drivingForceProperties", "type constantFlowRate;",
     "type constantFlow;", ["constantFlow", "constantFlowRate", "constantPressureGradient"]),
    ("no Ubar", "constant/drivingForceProperties", "Ubar 1.0;", "",
     ["Ubar", "constantFlowRateCoeffs"]),
    ("direction", "constant/drivingForceProperties", "direction (1 0 0);",
     "direction (0 0 0);", ["direction", "zero vector"]),
    ("no RK3", "system/fvSolution", "RK3 {", "rk3 {", ["RK3", "fvSolution"]),
    ("operators", "system/fvSolution", "operators generic;", "operators fast;",
     ["operators", "fast", "allowed values", "generic", "cartesian"]),
    ("no operators", "system/fvSolution", "operators generic;", "",
     ["operators", "RK3", "is missing", "allowed values", "generic", "cartesian"]),
    ("convection", "system/fvSolution", "operators generic;",
     "operators cartesian; convection quartic;",
     ["convection", "quartic", "linear", "cubic", "fourthOrder"]),
    ("convection with generic operators", "system/fvSolution", "operators generic;",
     "operators generic; convection fourthOrder;",
     ["convection", "operators cartesian", "operators generic", "div(phi,U)"]),
    # maxCo 1.5 of controlDict (below): above fourthOrder's stability limit,
    # sqrt(3)/max(4/3 sin k - 1/6 sin 2k) = 1.2622253
    ("maxCo over the convection's limit", "system/fvSolution", "operators generic;",
     "operators cartesian;", ["maxCo", "1.5", "above 1.2622253", "fourthOrder 1.26",
                              "system/fvSolution RK3"]),
]


def main():
    check = fc.Check("badInput")
    for index, (name, rel, old, new, words) in enumerate(CASES):
        # Numbered, so that the case path in the banner and in the error's
        # 'file:' line holds none of the words
        case = fc.channel_case("badInput-%02d" % index, (4, 8, 4), (1.0, 2.0, 1.0),
                               endTime=0.02, writeInterval=0.01)
        edit(case, rel, old, new)
        if name == "maxDi":
            edit(case, "system/controlDict", "runTimeModifiable false;",
                 "runTimeModifiable false; maxDi 0.9;")
            words = ["maxDi", "allowed range", "(0, 0.6]"]
        if name.startswith("maxCo over"):
            edit(case, "system/controlDict", "runTimeModifiable false;",
                 "runTimeModifiable false; maxCo 1.5;")
        fc.run_refused(check, name, case, ["ibmDemFoam"], words)
    check.done()


if __name__ == "__main__":
    main()
