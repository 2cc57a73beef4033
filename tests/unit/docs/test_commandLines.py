# SPDX-License-Identifier: GPL-3.0-or-later
"""Every benchmark and validation script answers --help and refuses an unknown option.

A script that ignores its command line runs in full on `--help` or on a misspelled
option, for minutes to hours, and rewrites its results file.  For each of
tests/benchmarks/*.py and tests/validation/*/run.py: `--help` must exit 0 within
TIMEOUT seconds printing a usage line, `--no-such-option` must exit non-zero within
TIMEOUT seconds, and neither may create or change a file of tests/results/.
Fails listing each script and what it did.
"""
import glob
import os
import signal
import subprocess
import sys

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
TIMEOUT = 30


def scripts():
    found = sorted(glob.glob(os.path.join(PROJECT, "tests", "benchmarks", "*.py"))
                   + glob.glob(os.path.join(PROJECT, "tests", "validation", "*", "run.py")))
    return [s for s in found if "__main__" in open(s).read()]


def results():
    return {p: os.stat(p).st_mtime_ns
            for p in glob.glob(os.path.join(PROJECT, "tests", "results", "*"))}


def call(script, option):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [os.path.join(PROJECT, "tests"), env.get("PYTHONPATH", "")])
    # its own process group: a script that runs on is stopped with all it started
    p = subprocess.Popen([sys.executable, script, option], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, env=env,
                         cwd=os.path.dirname(script), start_new_session=True)
    try:
        out, _ = p.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, ""
    return p.returncode, out


def main():
    found = scripts()
    if len(found) < 10:
        print("FAIL: only %d scripts found under tests/benchmarks and tests/validation" % len(found))
        return 1
    bad = []
    before = results()
    for s in found:
        name = os.path.relpath(s, PROJECT)
        code, out = call(s, "--help")
        if code != 0 or "usage" not in out.lower():
            bad.append("%s --help: exit %s%s" % (name, "timeout" if code is None else code,
                                                 "" if "usage" in out.lower() else ", no usage"))
        code, out = call(s, "--no-such-option")
        if code in (0, None):
            bad.append("%s --no-such-option: %s" % (name, "ran past %d s" % TIMEOUT
                                                    if code is None else "exit 0"))
        after = results()
        if after != before:
            bad.append("%s: changed tests/results (%s)" % (name, ", ".join(sorted(
                os.path.basename(p) for p in set(after) | set(before)
                if after.get(p) != before.get(p)))))
            before = after
    for b in bad:
        print("FAIL " + b)
    print("%d scripts, %d failures" % (len(found), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
