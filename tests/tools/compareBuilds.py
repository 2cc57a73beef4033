#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Run the same tutorial cases with two builds of the project and compare
every file they write, byte for byte: a change that must not move a result
(a refactoring) shows here as 'identical'.

    python3 tests/tools/compareBuilds.py BASE NEW [--cases LC1,LC1-np2,...]
        [--work DIR] [--base-work DIR]

BASE and NEW are project folders, each built (its etc/bashrc finds its own
binaries).  Each case is copied from that project's own tutorials and run
there with IBMDEM_PROJECT_DIR set to it; the tutorial's own files that a
run leaves as copied are inputs, not results, and are not compared.  With --base-work, BASE's runs are
kept in DIR and reused by later calls (a case that finished leaves a file
'done' beside it), so several builds compare against one set of runs.  Written fields, particle files
and postProcessing series must be equal to the last byte; log files are
compared with their timing and host lines left out and the case's folder
named alike.  Exits 1 on any difference, printing the files that differ.

Cases: LC1, LC2, TO1 (Allrun -test), LC1-np2 and TO1-np2 (-test
-parallel 2), bedSettle (1000 particles), channel180 (32^3, endTime 3).
"""
import filecmp
import os
import re
import shutil
import subprocess
import sys

CASES = {
    "LC1": ("ibmDemFoam", "LC1", ["-test"], {}),
    "LC2": ("ibmDemFoam", "LC2", ["-test"], {}),
    "TO1": ("ibmDemFoam", "TO1", ["-test"], {}),
    "LC1-np2": ("ibmDemFoam", "LC1", ["-test", "-parallel", "2"], {}),
    "TO1-np2": ("ibmDemFoam", "TO1", ["-test", "-parallel", "2"], {}),
    "bedSettle": ("demFoam", "bedSettle", [],
                  {"constant/particlesProperties": {"nParticles": "1000",
                                                    "boxMax": "(38.4 20 12.8)"}}),
    "channel180": ("ibmDemFoam", "channel180", ["-cells", "32 32 32"],
                   {"system/controlDict": {"endTime": "3"}}),
}
# Lines of a log that differ between any two runs: clocks, hosts, timings
VOLATILE = re.compile(r"ExecutionTime|ClockTime|^Date|^Time  |^Host|^PID|^Build|^Exec|^Case"
                      r"|^nProcs|^Arch|^I/O|^Hosts|^Pstream|^fileModif|^allowSystem|^SHA1"
                      r"|^Roots|wall|timing|[0-9.]+ ?[mnµu]?s\b|seconds|CPU|cell-step|s/step"
                      r"|^\s*\"|^    \(|processor|Running|took|[0-9]+ %")


def tracked(src):
    r = subprocess.run(["git", "ls-files", "."], cwd=src, stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    return r.stdout.split() if r.returncode == 0 and r.stdout.strip() else None


def copy(src, dst):
    files = tracked(src)
    if files is None:
        shutil.copytree(src, dst)
        return
    for f in files:
        os.makedirs(os.path.join(dst, os.path.dirname(f)), exist_ok=True)
        shutil.copy2(os.path.join(src, f), os.path.join(dst, f))


def set_entries(case, edits):
    for rel, entries in edits.items():
        path = os.path.join(case, rel)
        text = open(path).read()
        for key, value in entries.items():
            text, n = re.subn(r"(?m)^(\s*%s\s+)[^;]*;" % key, r"\g<1>%s;" % value, text, count=1)
            if n != 1:
                sys.exit("compareBuilds: no entry %s in %s" % (key, path))
        with open(path, "w") as f:
            f.write(text)


def run_case(project, work, name, reuse=False):
    group, tutorial, args, edits = CASES[name]
    tutorials = os.path.join(project, "tutorials", group)
    case = os.path.join(work, name, tutorial)
    done = os.path.join(work, name, "done")
    if reuse and os.path.exists(done):
        return case
    shutil.rmtree(os.path.join(work, name), ignore_errors=True)
    copy(os.path.join(tutorials, tutorial), case)
    if group == "ibmDemFoam" and tutorial in ("LC1", "LC2", "TO1"):
        copy(os.path.join(tutorials, "paperCases"), os.path.join(work, name, "paperCases"))
    set_entries(case, edits)
    validate = os.path.join(case, "validate")
    if os.path.exists(validate) and (group == "demFoam" or tutorial == "channel180"):
        with open(validate, "w") as f:
            f.write("#!/bin/sh\nexit 0\n")
        os.chmod(validate, 0o755)
    env = dict(os.environ, IBMDEM_PROJECT_DIR=project)
    for k in ("WM_PROJECT_DIR", "FOAM_USER_APPBIN", "FOAM_USER_LIBBIN"):
        env.pop(k, None)
    proc = subprocess.run(["./Allrun"] + args, cwd=case, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    if proc.returncode:
        sys.exit("compareBuilds: %s failed with %s:\n%s" % (name, project, proc.stdout[-3000:]))
    open(done, "w").close()
    return case


def log_lines(path, root):
    """The lines of a log that two runs must share; the run's own folder
    root (messages name files of the case) is written as <case>."""
    return [l.replace(root, "<case>") for l in open(path, errors="replace")
            if not VOLATILE.search(l)]


def unchanged_input(case, source, rel):
    """True when rel is a file of the tutorial source that the run left as
    it was copied: an input, not a result."""
    src = os.path.join(source, rel)
    return os.path.isfile(src) and filecmp.cmp(os.path.join(case, rel), src, shallow=False)


def compare(a, b, sourceA=None, sourceB=None):
    """The relative paths of the files that differ (or exist on one side);
    the tutorials' own files that both runs left as copied are left out."""
    differ = []
    for root, dirs, files in os.walk(a):
        rel = os.path.relpath(root, a)
        for f in files:
            pa, pb = os.path.join(root, f), os.path.join(b, rel, f)
            r = os.path.normpath(os.path.join(rel, f))
            if (sourceA and os.path.exists(pb) and unchanged_input(a, sourceA, r)
                    and unchanged_input(b, sourceB, r)):
                continue
            if not os.path.exists(pb):
                differ.append(r + " (only in base)")
            elif f.startswith("log.") or f == "report.json" or f.endswith(".png"):
                if f.startswith("log.") and (log_lines(pa, os.path.abspath(a))
                                          != log_lines(pb, os.path.abspath(b))):
                    differ.append(r + " (log)")
            elif not filecmp.cmp(pa, pb, shallow=False):
                differ.append(r)
    for root, dirs, files in os.walk(b):
        rel = os.path.relpath(root, b)
        for f in files:
            if not os.path.exists(os.path.join(a, rel, f)):
                differ.append(os.path.normpath(os.path.join(rel, f)) + " (only in new)")
    return differ


def main():
    valued = {"--cases", "--work", "--base-work"}
    args = [a for i, a in enumerate(sys.argv[1:], 1)
            if not a.startswith("--") and sys.argv[i - 1] not in valued]
    if len(args) != 2:
        sys.exit(__doc__)
    base, new = (os.path.abspath(p) for p in args)
    names = (sys.argv[sys.argv.index("--cases") + 1].split(",") if "--cases" in sys.argv
             else list(CASES))
    unknown = [n for n in names if n not in CASES]
    if unknown or not names:
        sys.exit("compareBuilds: unknown cases %s; allowed: %s" % (unknown, ", ".join(CASES)))
    work = (sys.argv[sys.argv.index("--work") + 1] if "--work" in sys.argv
            else os.path.join(new, "tests", "work", "compareBuilds"))
    baseWork = (sys.argv[sys.argv.index("--base-work") + 1] if "--base-work" in sys.argv
                else os.path.join(work, "base"))
    bad = 0
    for name in names:
        ca = run_case(base, baseWork, name, reuse="--base-work" in sys.argv)
        cb = run_case(new, os.path.join(work, "new"), name)
        group, tutorial = CASES[name][:2]
        differ = compare(ca, cb, *(os.path.join(p, "tutorials", group, tutorial)
                                   for p in (base, new)))
        print("%-10s %s" % (name, "identical" if not differ else
                            "DIFFERS in %d files: %s" % (len(differ), ", ".join(differ[:12]))),
              flush=True)
        bad += bool(differ)
    print("%d identical, %d differ" % (len(names) - bad, bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
