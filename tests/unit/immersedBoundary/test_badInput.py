#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad immersed-boundary input stops with a FatalError that names the
dictionary, the keyword and the allowed values or range (searched in the
error's own text only, not in the banner), and the run writes nothing: the
case tree is the same before and after."""
import os

from testlib import ibmcase as ic  # noqa: E402
from testlib import foamcase as fc  # noqa: E402

n = (16, 16, 16)
L = (2.0, 2.0, 2.0)
GOOD = {"active": "yes", "cloud": "particles", "kernel": "roma3", "nPasses": "2",
        "retraction": "0.3"}

SPHERE = [(1.0, 1.0, 1.0, 0.5)]

# name: (immersedBoundaryProperties entries changed (None: removed), the
#        particlesProperties motion, mesh cells, words the error must hold,
#        optional: {file: text} written into the case, the spheres, the
#        fluid density (particle density 2))
RAW = "raw:"     # a file written as it is, without the FoamFile header
CASES = {
    "kernelName": ({"kernel": "roma4"}, None, None,
                   ["immersedBoundaryProperties", "kernel", "roma4", "roma3", "peskin4"]),
    "passesZero": ({"nPasses": "0"}, None, None,
                   ["immersedBoundaryProperties", "nPasses", "[1, 20]"]),
    "retractionLarge": ({"retraction": "0.7"}, None, None,
                        ["immersedBoundaryProperties", "retraction", "[0, 0.5]"]),
    "unknownKeyword": ({"nPass": "2"}, None, None,
                       ["immersedBoundaryProperties", "nPass"]),
    "activeMissing": ({"active": None}, None, None,
                      ["immersedBoundaryProperties", "active"]),
    "densityRatioLow": ({}, "", None,
                        ["density ratio", "rhoP", "rhoF", "particlesProperties", "0.3"],
                        {}, SPHERE, 10.0),
    "rigidInnerLight": ({"innerFluid": "rigid"}, "", None,
                        ["density ratio", "rhoP", "rhoF", "1.2", "innerFluid", "integral"],
                        {}, SPHERE, 1.8),
    "innerFluidName": ({"innerFluid": "solid"}, "", None,
                       ["immersedBoundaryProperties", "innerFluid", "solid", "integral", "rigid"]),
    "virtualMassLarge": ({"virtualMass": "5"}, "", None,
                         ["immersedBoundaryProperties", "virtualMass", "[0, 4]"]),
    "volumeSamplesZero": ({"volumeSamples": "0"}, "", None,
                          ["immersedBoundaryProperties", "volumeSamples", "[1, 16]"]),
    "modeUnknown": ({}, "", None,
                    ["couplingProperties", "mode", "coupledd", "fluid", "dem", "fixedBed",
                     "coupled"],
                    {"constant/couplingProperties": "mode coupledd;\n"}),
    "modeNeedsForcing": ({"active": "no"}, "", None,
                         ["couplingProperties", "fixedBed", "immersedBoundaryProperties",
                          "active yes"],
                         {"constant/couplingProperties": "mode fixedBed;\n"}),
    # a file without the FoamFile header, which OpenFOAM would skip as absent
    "modeFileHeaderless": ({}, "", None, ["couplingProperties", "FoamFile", "header"],
                           {"constant/couplingProperties": RAW + "mode fixedBed;\n"}),
    "modeKeywordUnknown": ({}, "", None, ["couplingProperties", "modes"],
                           {"constant/couplingProperties": "mode coupled; modes dem;\n"}),
    "spheresOverlap": ({}, "", None, ["overlap", "force range"],
                       {"constant/couplingProperties": "mode coupled;\n"},
                       [(1.0, 1.0, 1.0, 0.5), (1.3, 1.0, 1.0, 0.5)]),
    "sphereOutside": ({}, "", None, ["outside", "domain"],
                      {"constant/couplingProperties": "mode coupled;\n"},
                      [(1.0, 2.5, 1.0, 0.5)]),
    "motionOmegaMissing": ({}, "prescribedMotion { U (1 0 0); }", None,
                           ["prescribedMotion", "omega"]),
    "nonCubicCells": ({}, None, (16, 16, 20), ["cubic", "spacing"]),
}


def main():
    chk = fc.Check("ibm bad input")
    for name, spec in CASES.items():
        change, motion, cells, words = spec[:4]
        files, spheres, rhoF = (tuple(spec[4:]) + ({}, SPHERE, 1.0)[len(spec) - 4:])
        entries = dict(GOOD)
        entries.update(change)
        ibm = "".join("%s %s;\n" % (k, v) for k, v in entries.items() if v is not None)
        case = ic.sphere_case("ibmBad-%02d" % list(CASES).index(name), cells or n, L,
                              spheres, 0.01, 1.0, 0.05, 0.01, ibm=ibm,
                              motion="holdAll yes;" if motion is None else motion)
        if rhoF != 1.0:
            fc.write(case, "constant/particlesProperties",
                     ic.particles_dict(motion or "", rhoF=rhoF))
        for path, text in files.items():
            if text.startswith(RAW):
                with open(os.path.join(case, path), "w") as f:
                    f.write(text[len(RAW):])
            else:
                fc.write(case, path, text)
        before = fc.tree(case, skip=("log.ibmDemFoam",))
        proc = fc.run(case, ["ibmDemFoam"], "ibmDemFoam", check=False)
        err = fc.fatal_error(proc.stdout)
        missing = [w for w in words if w not in err]
        after = fc.tree(case, skip=("log.ibmDemFoam",))
        chk.that(proc.returncode != 0 and err and not missing,
                 "%s: FatalError naming %s%s" % (name, words,
                                                 "; missing %s" % missing if missing else ""))
        chk.that(before == after, "%s: nothing written" % name)
    chk.done()


if __name__ == "__main__":
    main()
