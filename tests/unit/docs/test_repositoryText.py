# SPDX-License-Identifier: GPL-3.0-or-later
"""The tracked files speak of the project, not of the way it was made.

Scans every file of `git ls-files` (text files only) for
  - absolute paths of a build machine (/work/..., /tmp/...),
  - citations of files outside the repository (validation-data.md, a
    method.md that is not docs/method.md),
  - a diary of the work: numbered work periods, the build machine, commit
    hashes in prose (the patterns below, with the lines they must catch),
and checks that every source file and script carries the SPDX line of the
licence (GPL-3.0-or-later) in its first lines.  Fails listing file:line.
"""
import os
import re
import subprocess
import sys

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))

SKIP = (
    "LICENSE",
)
THIS = "tests/unit/docs/test_repositoryText.py"

# (what, regex); the words are split so that this file does not match itself
PATTERNS = [
    ("absolute path of a machine", r"(?<![\w./~$-])/(?:wo" r"rk|tm" r"p)/\S"),
    ("file outside the repository", r"validation-" r"data\.md"),
    ("file outside the repository",
     r"(?<![\w/(])(?<!docs/)(?<!\]\()meth" r"od\.md"),
    ("file outside the repository", r"shared/refer" r"ence"),
    ("diary", r"\b[Ss]ess" r"ion \d"),
    ("diary", r"\b[Rr]oun" r"d \d"),
    ("diary", r"\bthis " r"VM\b"),
    ("diary", r"\bcomm" r"its? [0-9a-f]{7}\b"),
]
PATTERNS = [(what, re.compile(rx)) for what, rx in PATTERNS]

SOURCE = re.compile(r"\.(C|H|c|py)$|(^|/)(Allrun|Allclean|Allwmake)[^/]*$|^etc/")
SPDX = "SPDX-License-Identifier: GPL-3.0-or-later"


def tracked():
    out = subprocess.run(["git", "ls-files"], cwd=PROJECT, capture_output=True,
                         text=True, check=True).stdout
    return [f for f in out.splitlines() if f and f != THIS and not f.startswith(SKIP)]


def text_of(path):
    try:
        with open(os.path.join(PROJECT, path), "rb") as fh:
            raw = fh.read()
    except OSError:
        return None
    if b"\0" in raw[:4096]:
        return None
    return raw.decode("utf-8", "replace")


# lines each pattern must catch, and lines none may catch (the scan's own check)
CAUGHT = ['"case": "/wo' 'rk/main/tests/work/x"', "see /tm" "p/ab/old", "`validation-" "data.md`",
          "`../shared/refer" "ence/meth" "od.md`", "(sess" "ion 15)", "rou" "nd 2 of",
          "this " "VM's cores", "before comm" "it 79c61f6"]
PASSED = ["tests/work/benchmarks/", "`docs/meth" "od.md`", "[the method](meth" "od.md)",
          "a sess" "ion of the cluster", "round-off", "comm" "it of the build"]


def self_check():
    bad = [s for s in CAUGHT if not any(rx.search(s) for _, rx in PATTERNS)]
    bad += [s for s in PASSED if any(rx.search(s) for _, rx in PATTERNS)]
    for s in bad:
        print("the patterns misjudge: %r" % s)
    return not bad


def main():
    if not self_check():
        return 1
    hits, missing = [], []
    for f in tracked():
        text = text_of(f)
        if text is None:
            continue
        # newlines as spaces, so that a phrase broken over two lines is caught too
        flat = text.replace("\n", " ")
        lines = text.split("\n")
        for what, rx in PATTERNS:
            if f.startswith("docs/") and rx.pattern.startswith("(?<![\\w/(])"):
                continue    # in docs/, method.md is docs/method.md
            for m in rx.finditer(flat):
                n = text.count("\n", 0, m.start()) + 1
                hits.append("%s:%d: %s: %s" % (f, n, what, lines[n - 1].strip()[:120]))
        first = text.splitlines()[:1]
        script = bool(first) and first[0].startswith("#!")
        if (SOURCE.search(f) or script) and SPDX not in "\n".join(text.splitlines()[:3]):
            missing.append(f)
    for h in hits:
        print(h)
    for f in missing:
        print("%s:1: no '%s' in its first lines" % (f, SPDX))
    print("%d hits, %d files without the SPDX line" % (len(hits), len(missing)))
    print("PASS" if not hits and not missing else "FAIL")
    return 0 if not hits and not missing else 1


if __name__ == "__main__":
    sys.exit(main())
