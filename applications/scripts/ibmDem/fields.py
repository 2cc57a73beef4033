# SPDX-License-Identifier: GPL-3.0-or-later
"""Fields of a case's time folders: the internalField of a volField, the
latest time, the relative L2 difference of two fields.  Plain python."""
import math
import os
import re


def read_internal(case, time_name, field):
    """internalField of a volField as a list of floats or of 3-tuples."""
    with open(os.path.join(case, time_name, field)) as f:
        text = f.read()
    m = re.search(r"internalField\s+(uniform|nonuniform)", text)
    rest = text[m.end():]
    if m.group(1) == "uniform":
        raise ValueError("uniform internalField in %s/%s" % (time_name, field))
    rest = rest[rest.index("\n", rest.index(">") if ">" in rest[:40] else 0):]
    start = rest.index("(")
    n = int(rest[:start].split()[-1])
    body = rest[start + 1:]
    if body.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    return [float(x) for x in body[:body.index(")")].split()[:n]]


def latest_time(case):
    times = []
    for d in os.listdir(case):
        try:
            times.append((float(d), d))
        except ValueError:
            pass
    return max(times)[1]


def l2_relative(values, exact):
    num = sum((a - b) ** 2 for a, b in zip(values, exact))
    den = sum(b ** 2 for b in exact)
    return math.sqrt(num / den)
