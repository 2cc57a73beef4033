# SPDX-License-Identifier: GPL-3.0-or-later
"""Read the flowStatistics output and compare it with Moser, Kim & Mansour (1999).

Plain standard-library Python: used by the tests, by the channel180 case's
validate script and by applications/scripts/plotChannelStatistics.
"""
import glob
import math
import os

# Moser, Kim & Mansour (1999, Phys. Fluids 11), chan180.means, downsampled:
# (y+, U+)
MKM_UPLUS = [(5.338, 5.113), (8.990, 7.905), (19.02, 12.07), (30.02, 13.87),
             (46.14, 15.10), (65.12, 15.99), (98.04, 17.09), (134.8, 17.91),
             (173.8, 18.30)]
MKM_RETAU = 178.12
COLUMNS = "y yPlus U V W uu vv ww uv uw vw p nuDUdy totalStress".split()


def output_times(case, name="channelStatistics", what="profiles.dat"):
    """Sorted (time, path) of postProcessing/<name>/<time>/<what>."""
    found = []
    for path in glob.glob(os.path.join(case, "postProcessing", name, "*", what)):
        try:
            found.append((float(os.path.basename(os.path.dirname(path))), path))
        except ValueError:
            pass
    return sorted(found)


def read_profiles(path):
    """Header values (floats where they parse) and the columns of profiles.dat."""
    head, rows = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] != "y" and words[0] != "flowStatistics:":
                    for key, value in zip(words[::2], words[1::2]):
                        try:
                            head[key] = float(value)
                        except ValueError:
                            head[key] = value
            elif line.strip():
                rows.append([float(x) for x in line.split()])
    cols = {c: [r[i] for r in rows] for i, c in enumerate(COLUMNS)}
    return {"head": head, "cols": cols}


def read_history(path):
    """Columns of history.dat: time, tauBottom, tauTop, uRms, vRms, wRms, Ubulk."""
    names = ["time", "tauBottom", "tauTop", "uRms", "vRms", "wRms", "Ubulk"]
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(x) for x in line.split()])
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


def wall_units(prof):
    """The profile in wall units against the distance from the nearest wall;
    a closed channel is folded (both halves averaged, u'v' antisymmetric)."""
    h, c = prof["head"], prof["cols"]
    uTau, nu = h["uTau"], h["nu"]
    n = len(c["y"])
    y = [v - h["y0"] for v in c["y"]]
    m = n // 2 if h["channel"] == "closed" else n
    out = {"yPlus": [], "eta": [], "UPlus": [], "uuPlus": [], "vvPlus": [], "wwPlus": [],
           "uvPlus": []}
    for j in range(m):
        k = n - 1 - j if h["channel"] == "closed" else j
        out["yPlus"].append(y[j] * uTau / nu)
        out["eta"].append(y[j] / h["h"])
        out["UPlus"].append(0.5 * (c["U"][j] + c["U"][k]) / uTau)
        for s in ("uu", "vv", "ww"):
            out[s + "Plus"].append(0.5 * (c[s][j] + c[s][k]) / uTau ** 2)
        uv = 0.5 * (c["uv"][j] - c["uv"][k]) if k != j else c["uv"][j]
        out["uvPlus"].append(uv / uTau ** 2)
    return out


def interpolate(xs, ys, x):
    """Quadratic interpolation through the three points nearest x."""
    i = min(range(len(xs)), key=lambda k: abs(xs[k] - x))
    i = max(1, min(len(xs) - 2, i))
    x0, x1, x2 = xs[i - 1:i + 2]
    y0, y1, y2 = ys[i - 1:i + 2]
    return (y0 * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2))
            + y1 * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2))
            + y2 * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1)))


def uplus_error(prof, lo=5.0, hi=150.0):
    """Relative L2 error of U+(y+) against MKM's points in [lo, hi]."""
    w = wall_units(prof)
    ref = [(yp, up) for yp, up in MKM_UPLUS if lo <= yp <= hi]
    ours = [interpolate(w["yPlus"], w["UPlus"], yp) for yp, _ in ref]
    num = sum((a - b) ** 2 for a, (_, b) in zip(ours, ref))
    return math.sqrt(num / sum(b ** 2 for _, b in ref)), list(zip([r[0] for r in ref], ours))


def stress_line_deviation(prof):
    """Max |total shear stress - tau_w (1 - y/h)| / tau_w over the layers:
    in a statistically steady state the total stress is this straight line
    (tau_w = u_tau^2; zero at the centre of a closed channel, at the free
    surface of an open one)."""
    h, c = prof["head"], prof["cols"]
    tw = h["uTau"] ** 2
    dev = [abs(t - tw * (1 - (y - h["y0"]) / h["h"])) / tw
           for y, t in zip(c["y"], c["totalStress"])]
    return max(dev)
