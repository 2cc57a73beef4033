# SPDX-License-Identifier: GPL-3.0-or-later
"""A case's particle cloud (lagrangian/<cloud>/ of a time folder): its
fields, and the particles as a list of dicts.  Plain python."""
import os
import re


def read_field(case_dir, time, name, cloud="particles"):
    """A cloud field: a list of floats, ints or 3-tuples (ascii)."""
    with open(os.path.join(case_dir, time, "lagrangian", cloud, name)) as f:
        text = f.read()
    text = text[text.index("}") + 1:]
    m = re.search(r"(\d+)\s*([({])", text)
    n = int(m.group(1))
    body = text[m.end():]
    if n == 0:
        return []
    if m.group(2) == "{":   # uniform list: N{value}
        v = body[:body.index("}")].strip()
        one = (tuple(float(x) for x in v.strip("()").split()) if v.startswith("(")
               else (float(v) if ("." in v or "e" in v) else int(v)))
        return [one] * n
    if body.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(x) for x in v.split()) for v in vals]
    vals = body[:body.index(")")].split()[:n]
    return [float(v) if ("." in v or "e" in v) else int(v) for v in vals]


def state(case_dir, time, cloud="particles"):
    """The particles at time, ordered by id: list of dicts."""
    ids = read_field(case_dir, time, "id", cloud)
    cols = {k: read_field(case_dir, time, k, cloud)
            for k in ("centre", "d", "U", "omega", "fixed")}
    parts = [dict(id=ids[i], x=cols["centre"][i], d=cols["d"][i], U=cols["U"][i],
                  omega=cols["omega"][i], fixed=cols["fixed"][i]) for i in range(len(ids))]
    return sorted(parts, key=lambda p: p["id"])
