# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers shared by the benchmarks: the command line, figures with units, and what was run on."""
import argparse
import json
import os
import platform
import subprocess

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def options(doc, *flags):
    """The benchmark's command line from (name, type, default, help) tuples: --help prints
    doc, and an unknown or malformed option stops before anything runs (a misspelled one
    would otherwise run the whole benchmark and rewrite its results file)."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    for name, kind, default, text in flags:
        if kind is bool:
            ap.add_argument(name, action="store_true", help=text)
        else:
            ap.add_argument(name, type=kind, default=default, help="%s (%s)" % (text, default))
    return ap.parse_args()


def fig(value, unit):
    return {"value": value, "unit": unit}


def git_commit():
    try:
        return subprocess.check_output(["git", "-C", PROJECT, "rev-parse", "HEAD"],
                                       text=True, stderr=subprocess.DEVNULL).strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or None


def vector_extensions():
    """The SIMD extensions of the CPU (the model name does not tell them)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = line.split(":", 1)[1].split()
                    return sorted(f for f in flags if f.startswith(("avx", "sse", "fma")))
    except OSError:
        pass
    return []


def machine(load_before=None):
    """Core count, CPU, platform and the load average at start and end."""
    load_before = load_before if load_before is not None else os.getloadavg()
    return {"cpu_count": os.cpu_count(), "cpu model": cpu_model(),
            "vector extensions": vector_extensions(), "commit": git_commit(),
            "platform": platform.platform(),
            "load average (1, 5, 15 min) at the start": load_before,
            "load average (1, 5, 15 min) at the end": os.getloadavg()}


def write_json(path, report):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
