# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input to the bed-analysis function objects stops the run with a
FatalError that names the keyword and the allowed values or range (the
words are searched as whole words in the FatalError's own text; the cases
are numbered so that their paths hold none of them) and writes nothing
(fc.run_refused).

Deliberately wrong input (the test must fail): --wrong valid gives the
first case a valid threshold (0.5): postProcess runs and writes its
results."""
import argparse
import os

from testlib import bedcase as bc  # noqa: E402
fc = bc.fc

N, L = (8, 8, 4), (4.0, 4.0, 2.0)
SPHERE = [dict(x=(2.0, 1.0, 1.0), d=0.8)]
FLOW = ["channel closed;"]
CASES = [
    # function object, its lines, words in the message
    ("bedInterface", ["threshold 1.5;"], ["threshold", "allowed range is (0, 1)"]),
    ("bedInterface", ["treshold 0.2;"], ["Unknown keyword 'treshold'", "threshold"]),
    ("bedInterface", ["celerityLag 0;"], ["celerityLag", "[1, inf)"]),
    ("bedInterface", ["cloud beads;"], ["No particle state", "beads"]),
    ("particleFlux", ["clod beads;"], ["Unknown keyword 'clod'", "cloud"]),
    ("bedFlowParameters", [], ["'channel'", "is missing", "closed", "open"]),
    ("bedFlowParameters", ["channel pipe;"], ["'pipe'", "closed", "open"]),
    ("bedFlowParameters", FLOW + ["fitRange (0.8 0.2);"], ["fitRange", "(0.8, 1]"]),
    ("bedFlowParameters", FLOW + ["fitRange (0.45 0.5);"], ["fitRange", "two or more"]),
    ("bedFlowParameters", FLOW + ["D -1;"], ["'D'", "(0, inf)"]),
    ("bedFlowParameters", FLOW, ["rhoF > 0"], "rhoF 0"),
]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--wrong", choices=("valid",))
    wrong = parser.parse_args().wrong
    check = fc.Check("badInput")
    for k, case in enumerate(CASES):
        typ, lines, words = case[:3]
        if wrong and k == 0:
            lines = ["threshold 0.5;"]
        cloud = bc.CLOUD.replace("rhoF 1.0", case[3]) if len(case) > 3 else bc.CLOUD
        c = bc.case("bad-%02d" % k, N, L, {"f": (typ, lines)}, cloud=cloud)
        cls, body = fc.field_file("[0 1 -1 0 0 0 0]", "uniform (1 0 0)", bc.dc.patches())
        fc.write(c, "0/U", body, cls)
        bc.write_state(c, SPHERE, N, L)
        fc.run_refused(check, "%s %s" % (typ, " ".join(lines)), c, ["postProcess"], words)

    # At a time without a written state (executed every step in a run)
    c = bc.case("bad-run", N, L, {"f": ("particleFlux", [])}, endTime=0.3, deltaT=0.1)
    ctrl = os.path.join(c, "system", "controlDict")
    with open(ctrl) as f:
        text = f.read().replace("executeControl writeTime;", "executeControl timeStep;")
    with open(ctrl, "w") as f:
        f.write(text)
    bc.write_state(c, SPHERE, N, L)
    # time 0's analysis (of its written state) is kept: no time folder
    fc.run_refused(check, "executed at a step without a written state", c, ["demFoam"],
                   ["No particle state", "executeControl writeTime"], times_only=True)
    check.done()


if __name__ == "__main__":
    main()
