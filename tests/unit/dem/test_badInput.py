# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad DEM input stops demFoam with a FatalError that names the keyword (or
file line) and the allowed range, and nothing already written is lost:
the state at the start time is untouched and no time is written.  The
words are searched in the FatalError's own text (fc.fatal_error), and the
cases are numbered so that their path holds none of them; every file of the
case is compared before and after the run."""
import re

from testlib import demcase as dc  # noqa: E402
fc = dc.fc

CONTACT = "forceRange 0.1; kn 1e4; epsD 0.3; muC 0.4;"
RANDOM = ("initialParticles { type random; randomCoeffs { nParticles 20;"
          " diameters (1.0); seed 1; } }")
FILE = 'initialParticles { type file; fileCoeffs { file "constant/particles.dat"; } }'
GOOD_FILE = "1 1 1 1\n3 1 1 1\n"

CASES = [
    # name, properties (contact, initial, extra), file, words in the message
    ("epsD", ("forceRange 0.1; kn 1e4; epsD 1.5; muC 0.4;", "", ""), None,
     ["epsD", "allowed range is (0, 1]"]),
    ("epsD0", ("forceRange 0.1; kn 1e4; epsD 0; muC 0.4;", "", ""), None,
     ["epsD", "(0, 1]"]),
    ("muC", ("forceRange 0.1; kn 1e4; epsD 0.3; muC -0.1;", "", ""), None,
     ["muC", "allowed range is [0, inf)"]),
    ("missingMuC", ("forceRange 0.1; kn 1e4; epsD 0.3;", "", ""), None,
     ["'muC' is missing", "[0, inf)"]),
    ("misspelled", ("forceRange 0.1; kn 1e4; epsd 0.3; muC 0.4;", "", ""), None,
     ["Unknown keyword 'epsd'", "epsD"]),
    ("bothKn", ("forceRange 0.1; kn 1e4; knByWeight 17000; epsD 0.3; muC 0.4;", "", ""),
     None, ["exactly one of", "kn", "knByWeight"]),
    ("forceRange", ("forceRange -1; kn 1e4; epsD 0.3; muC 0.4;", "", ""), None,
     ["forceRange", "(0, inf)"]),
    ("nSubSteps", (CONTACT, "", ""), None, ["nSubSteps", "auto or an integer in [1, inf)"]),
    ("buoyancy", (CONTACT, "", ""), None, ["buoyancy", "yes or no"]),
    ("contactModel", (CONTACT, "", "contactModel hertz;"), None,
     ["hertz", "linearSpringDashpot"]),
    ("vectorise", (CONTACT, "", "vectorise sse;"), None,
     ["vectorise", "yes", "no", "avx2", "avx512"]),
    ("diameters", (CONTACT, RANDOM.replace("(1.0)", "(-1)"), ""), None,
     ["diameters", "(0, inf)"]),
    ("fileDiameter", (CONTACT, FILE, ""), "1 1 1 1\n3 1 1 0\n",
     ["line 2", "diameter 0", "(0, inf)"]),
    ("outside", (CONTACT, FILE, ""), "1 1 1 1\n3 1 9 1\n", ["outside the domain"]),
    ("overlap", (CONTACT, FILE, ""), "1 1 1 1\n1.85 1 1 1\n",
     ["overlap by", "more than the force range 0.1"]),
    ("wallOverlap", (CONTACT, FILE, ""), "1 0.35 1 1\n", ["overlaps a wall"]),
    ("fileLine", (CONTACT, FILE, ""), "1 1 1 1\n3 1 x 1\n", ["line 2", "x y z d [fixed]"]),
    # a state at the start time (a restart, or demFoam's bed read again)
    ("stateBelowWall", (CONTACT, "", ""), None,
     ["0/lagrangian/particles", "index 1 id 1", "(3 -0.5 1)", "outside the walls y = 0"]),
    ("stateOneCentre", (CONTACT, "", ""), None,
     ["0/lagrangian/particles", "id 0", "id 1", "overlap by 1 (10 Delta_c, 1 D)"]),
    ("stateWallOverlap", (CONTACT, "", ""), None,
     ["0/lagrangian/particles", "index 1 id 1", "overlaps the wall at y = 0 by 0.2", "(2 Delta_c"]),
]

# The states of the cases named state... (the others: two spheres apart)
STATES = {
    "stateBelowWall": [dict(x=(1, 1, 1), d=1.0), dict(x=(3, -0.5, 1), d=1.0)],
    "stateOneCentre": [dict(x=(1, 1, 1), d=1.0), dict(x=(1, 1, 1), d=1.0)],
    "stateWallOverlap": [dict(x=(1, 1, 1), d=1.0), dict(x=(3, 0.3, 1), d=1.0)],
}


def main():
    check = fc.Check("badInput")
    for index, (name, (contact, initial, extra), text, words) in enumerate(CASES):
        props = dc.properties(contact, initial, extra=extra)
        if name == "nSubSteps":
            props = props.replace("nSubSteps auto;", "nSubSteps 0;")
        if name == "buoyancy":
            props = props.replace("buoyancy no;", "buoyancy maybe;")
        if name == "contactModel":
            props = props.replace("contactModel linearSpringDashpot;", "")
        files = {"constant/particles.dat": text} if text else None
        # Numbered, so that the case path (banner, the error's 'file:' line)
        # holds none of the words
        c = dc.case("badInput-%02d" % index, (4, 4, 4), (4.0, 4.0, 4.0), props, 0.01, 0.01,
                    extra_files=files)
        if not initial:
            dc.write_state(c, STATES.get(name, [dict(x=(1, 1, 1), d=1.0),
                                                dict(x=(3, 1, 1), d=1.0)]))
        fc.run_refused(check, name, c, ["demFoam"], words)
    check.done()


if __name__ == "__main__":
    main()
