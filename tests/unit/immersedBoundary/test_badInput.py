#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad immersed-boundary input stops with a FatalError that names the
dictionary, the keyword and the allowed values or range (searched as whole
words in the error's own text only, not in the banner: the unknown keyword
nPass is not found in the allowed nPasses, nor the allowed mode coupled in
the bad coupledd), and the run writes nothing: the case tree is the same
before and after (fc.run_refused).

Deliberately wrong input (the test must fail):
  --wrong keyword  the unknown keyword is kernal, not nPass: the message
                   holds nPass only inside the allowed nPasses;
  --wrong value    the unknown mode's message is cut before its allowed
                   values: it holds coupled only inside coupledd.
"""
import argparse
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
                       ["Unknown keyword 'nPass'", "immersedBoundaryProperties",
                        "allowed keywords", "nPasses"]),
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
                    ["couplingProperties", "Keyword 'mode'", "is 'coupledd'",
                     "allowed values are", "fluid", "dem", "fixedBed", "coupled"],
                    {"constant/couplingProperties": "mode coupledd;\n"}),
    "modeNeedsForcing": ({"active": "no"}, "", None,
                         ["couplingProperties", "fixedBed", "immersedBoundaryProperties",
                          "active yes"],
                         {"constant/couplingProperties": "mode fixedBed;\n"}),
    # a file without the FoamFile header, which OpenFOAM would skip as absent
    "modeFileHeaderless": ({}, "", None, ["couplingProperties", "FoamFile", "header"],
                           {"constant/couplingProperties": RAW + "mode fixedBed;\n"}),
    "modeKeywordUnknown": ({}, "", None, ["Unknown keyword 'modes'", "couplingProperties",
                                          "allowed keywords", "mode"],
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
    parser = argparse.ArgumentParser()
    parser.add_argument("--wrong", choices=("keyword", "value"))
    wrong = parser.parse_args().wrong
    chk = fc.Check("ibm bad input")
    for name, spec in CASES.items():
        change, motion, cells, words = spec[:4]
        if wrong == "keyword" and name == "unknownKeyword":
            change = {"kernal": "2"}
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
        err = fc.run_refused(chk, name, case, ["ibmDemFoam"], words)
        if wrong == "value" and name == "modeUnknown":
            cut = err[:err.find("allowed values")]
            missing = fc.missing_words(cut, words)
            chk.that(not missing, "%s, cut before its allowed values: names %s (missing %s)"
                     % (name, words, missing))
    chk.done()


if __name__ == "__main__":
    main()
