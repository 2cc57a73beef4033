#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A/B timing of demFoam builds on one case (a developer's tool: prints, writes nothing).

Each variant is a folder holding a demFoam binary and its libdem.so (copy them from
platforms/*/bin and platforms/*/lib after building each version). The variants run
interleaved, pinned to core 0 (1 rank) or under mpirun (2 ranks), and the minimum over the
repetitions of each part of the `DEM timing` report is printed, in ns per particle-substep:
on a shared machine the minimum is the steadiest figure of a code's own cost.

    python3 tests/tools/dem_ab.py --case tests/work/benchmarks/dem-vs-liggghts-10000/demFoam-np1 \\
        --reps 5 old=../old-build new=../new-build
"""
import argparse
import os
import re
import shutil
import subprocess

PARTS = ("total", "contacts", "sums, kicks and drift", "ghosts and list check", "list rebuilds")


def timing(text, rank):
    """The parts of the last processor's DEM timing report (rank-prefixed in parallel)."""
    prefix = r"\[%d\] " % rank if rank is not None else ""
    out = {}
    m = re.search(r"^%sDEM timing .*?, ([0-9.eE+-]+) ns per particle-substep" % prefix, text, re.M)
    if m:
        out["total"] = float(m.group(1))
    for part in PARTS[1:]:
        m = re.search(r"^%s\s*%s: \S+ s, ([0-9.eE+-]+) ns" % (prefix, re.escape(part)), text, re.M)
        if m:
            out[part] = float(m.group(1))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", required=True, help="a prepared demFoam case (decomposed for 2 ranks)")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--ranks", type=int, choices=(1, 2), default=1)
    ap.add_argument("variants", nargs="+", help="name=folder with demFoam and libdem.so")
    args = ap.parse_args()

    variants = []
    for v in args.variants:
        name, _, folder = v.partition("=")
        exe = os.path.join(folder, "demFoam")
        if not os.access(exe, os.X_OK):
            ap.error("%s: no executable %s" % (name, exe))
        variants.append((name, os.path.abspath(folder)))

    best = {name: {} for name, _ in variants}
    for rep in range(args.reps):
        for name, folder in variants:
            env = dict(os.environ, LD_LIBRARY_PATH=folder + ":" + os.environ.get("LD_LIBRARY_PATH", ""))
            exe = os.path.join(folder, "demFoam")
            if args.ranks == 1:
                cmd = (["taskset", "-c", "0"] if shutil.which("taskset") else []) + [exe]
            else:
                cmd = ["mpirun", "-np", "2", "-x", "LD_LIBRARY_PATH", exe, "-parallel"]
            r = subprocess.run(cmd, cwd=args.case, env=env, capture_output=True, text=True)
            if r.returncode:
                raise SystemExit("%s failed (exit %d):\n%s" % (name, r.returncode, r.stdout[-2000:]))
            t = timing(r.stdout, None if args.ranks == 1 else 1)
            for part, value in t.items():
                best[name][part] = min(value, best[name].get(part, value))
            print("rep %d %-8s %s" % (rep + 1, name, "  ".join("%s %.2f" % (p.split(",")[0], t[p])
                                                         for p in PARTS if p in t)), flush=True)

    print("\nminimum over %d repetitions, ns per particle-substep%s:"
          % (args.reps, "" if args.ranks == 1 else " (processor 1)"))
    for name, _ in variants:
        print("%-8s %s" % (name, "  ".join("%s %.2f" % (p.split(",")[0], best[name][p])
                                           for p in PARTS if p in best[name])))


if __name__ == "__main__":
    main()
