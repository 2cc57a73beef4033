# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's validation and performance tables equal the output of
tests/tools/readmeTables.py (generated from tests/results/*.json): a result
file that changes without `readmeTables.py --write` fails here.  Also checks
that every case the script knows gives its row, and that the README stays
short (at most 200 lines)."""
import os
import subprocess
import sys

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
SCRIPT = os.path.join(PROJECT, "tests", "tools", "readmeTables.py")


def main():
    ok = True
    out = subprocess.run([sys.executable, SCRIPT], capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stderr)
        return 1
    if out.stderr.strip():
        print("rows the script could not make:\n" + out.stderr)
        ok = False
    with open(os.path.join(PROJECT, "README.md")) as fh:
        readme = fh.read()
    if out.stdout.strip() not in readme:
        print("README.md's tables differ from readmeTables.py's output; run\n"
              "    python3 tests/tools/readmeTables.py --write")
        ok = False
    lines = readme.count("\n")
    print("README.md: %d lines" % lines)
    if lines > 200:
        print("README.md is longer than 200 lines: move detail to docs/")
        ok = False
    check = subprocess.run([sys.executable, SCRIPT, "--check"])
    if check.returncode != 0:
        ok = False
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
