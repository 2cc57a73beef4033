"""Helpers shared by the benchmarks: figures with units, and what was run on."""
import os
import platform
import subprocess

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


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
