#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost model (not a test) of the communication of the cartesian fluid step:
bytes and messages per step per rank of poissonFFT's transposes and of the
halo exchanges, as functions of the grid, the rank count and the processor
boxes; calibrated and checked against tests/results/fluid-scaling.json
(1 and 2 ranks), then projected to the paper's case TO1 (3072 x 384 x 768
cells on 576 cores).

Per direct solve (a Poisson solve, or a Helmholtz solve of one velocity
component) poissonFFT's slab path (serial, splits in y with periodic y,
splits in x and z) moves the field twice each way:
  boxes -> y-slabs: the part of the rank's box outside its own slab,
      8 bytes per cell, one message per slab owner it overlaps;
  slab spectrum -> columns: (Ny/P) Nz (Nx/2+1) complex values (16 bytes)
      less the rank's own share, one message to every other rank;
and back.  With P > Ny only Ny ranks own a plane (slabs of one plane).
Its pencil path (splits in x only or z only) moves the box's spectrum after
the transform in its complete periodic direction once each way, less the
rank's own share, one message to every other rank; split in y too (walls),
the same within each group of boxes sharing their planes, and then the
layer solves' two exchanges among the py ranks holding the same lines:
the separators' equations (8 doubles per line) to the rank that solves
the line, two solved separators (4 doubles) back.  The layer path (splits
in y only, walls) moves only those.
Per stage the halo exchanges are OpenFOAM's processor-patch updates:
3 of U (3 components) and 1 each of psi and p, 8 bytes per patch face.
A step is 3 stages; Crank-Nicolson: 4 solves per stage, explicit: 1.

Time model of one exchange: t = (c_sent + c_local) / beta + messages * alpha,
with c_local the bytes packed or copied locally; beta is fitted to the
2-rank runs split in x of the first grid (the pencil exchange alone), alpha
is the cluster's figure below; the 2-rank runs split in y and the other grid
are the check.  On the cluster the sent bytes go at the node's share of the
network instead, or at the local copy bandwidth within a node (TO1 below,
for the slab path's 24 x 24 boxes and for the pencil path split in x and y
in groups of consecutive ranks).

Usage: python3 tests/benchmarks/fluid_costmodel.py   # -> tests/results/fluid-costmodel.json
"""
import argparse
import datetime
import json
import os

from testlib.benchutil import PROJECT, fig, git_commit, write_json  # noqa: E402

RESULTS = os.path.join(PROJECT, "tests", "results")
SOLVES_PER_STEP = {"ibmDemFoam": 12, "ibmDemFoam explicit": 3}
HALO_FIELDS_PER_STEP = 3 * (3 * 3 + 2)      # scalar fields exchanged, per step
# TO1 and an assumed cluster (stated in the output)
TO1 = {"cells": (3072, 384, 768), "ranks": 576,
       # the slab path's 24 x 24 boxes, and the pencil path split in x and y
       # (groups of Px consecutive ranks, a node's 48 or a divisor of it)
       "boxes": ((24, 1, 24), (48, 12, 1), (24, 24, 1), (96, 6, 1), (192, 3, 1))}
CLUSTER = {"cores per node": 48, "injection bandwidth per node (GB/s)": 12.5,
           "latency per message (s)": 2e-6,
           "memory bandwidth per core relative to this machine's 1-core run": 0.5,
           "local copy bandwidth per core (GB/s)": 5.0}


def share(n, P, p):
    return n * p // P


def solve_traffic(n, P, boxes):
    """Per rank, the busiest (a slab owner), one solve, both directions of both
    moves: bytes sent or received (the larger), bytes copied locally (own part,
    packing, unpacking), messages."""
    Nx, Ny, Nz = n
    px, py, pz = boxes
    cells = Nx * Ny * Nz / P
    if P > 1 and px == 1 and pz == 1:
        # layer path: plane FFTs in place; the separators' equations (8
        # doubles per line) to the rank that solves the line, and two solved
        # separators (4 doubles) back, to and from each other rank
        layer = 96.0 * Nz * (Nx // 2 + 1) * (P - 1) / P
        return {"bytes sent": layer, "bytes copied locally": 0.0,
                "messages": 4 * (P - 1), "box <-> slab bytes sent": 0.0,
                "slab <-> column bytes sent": 0.0, "layer bytes sent": layer}
    if P > 1 and (px == 1 or pz == 1):
        # pencil path: r2c in the box's complete periodic direction r, one
        # exchange each way of the box's spectrum less the own share; the
        # received part is copied into the columns, and split in x the
        # y-layers go through tiles (real in, spectrum out)
        # split in y too: the same within each group of G = P/py boxes
        # sharing their planes, then the layer all-gather among py ranks
        Nr, Na = (Nz, Nx) if pz == 1 else (Nx, Nz)
        G = P // py
        spec = 16.0 * (Na / G) * (Ny / py) * (Nr // 2 + 1)
        sent = spec * (1 - 1 / G)
        tiles = 8 * cells + spec if pz == 1 else 0
        layer = 96.0 * Na * (Nr // 2 + 1) / G * (py - 1) / py
        return {"bytes sent": 2 * sent + layer, "bytes copied locally": 2 * (sent + tiles),
                "messages": 2 * (G - 1) + 4 * (py - 1), "box <-> slab bytes sent": 0.0,
                "slab <-> column bytes sent": 2 * sent, "layer bytes sent": layer,
                "pencil group": G}
    C = Nz * (Nx // 2 + 1)
    bx, by, bz = Nx / px, Ny / py, Nz / pz
    planes = -(-Ny // P)                          # ceil: slab of the busiest owner
    slab_owners = min(P, Ny)
    own = min(planes, by) * bx * bz
    box_send, box_recv = 8 * (cells - own), 8 * (planes * Nx * Nz - own)
    box_msgs = max(-(-by // planes), px * pz * -(-planes // by)) - 1 if P > 1 else 0
    spec = 16.0 * planes * C
    cols = -(-C // P)
    col_send = spec * (1 - 1 / P)
    col_recv = 16.0 * Ny * cols * (1 - 1 / slab_owners) if P > 1 else 0.0
    col_msgs = P - 1
    box, col = max(box_send, box_recv), max(col_send, col_recv) if P > 1 else 0.0
    # a box that is its slab in plane order is transformed in place
    direct = px == 1 and pz == 1 and py == P and Ny % P == 0
    local = (0 if direct else 8 * cells + box_recv) + (spec + col_recv if P > 1 else 0)
    return {"bytes sent": 2 * (box + col), "bytes copied locally": 2 * local,
            "messages": 2 * (box_msgs + col_msgs),
            "box <-> slab bytes sent": 2 * box, "slab <-> column bytes sent": 2 * col}


def halo_traffic(n, boxes):
    """Per rank per step: bytes sent and messages of the halo exchanges."""
    Nx, Ny, Nz = n
    px, py, pz = boxes
    bx, by, bz = Nx / px, Ny / py, Nz / pz
    faces, msgs = 0.0, 0
    # x and z periodic: two neighbours from 2 ranks on; y walls: one at 2
    for p, area, sides in ((px, by * bz, 2), (py, bx * bz, 1 if py == 2 else 2),
                           (pz, bx * by, 2)):
        if p > 1:
            faces += sides * area
            msgs += sides
    return {"bytes sent": HALO_FIELDS_PER_STEP * 8 * faces,
            "messages": HALO_FIELDS_PER_STEP * msgs}


def parts(entry):
    p = entry["poissonFFT parts, rank 0 (last repetition)"]
    return {k: v["value"] * 1e-3 for k, v in p.items() if isinstance(v, dict)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scaling", default=os.path.join(RESULTS, "fluid-scaling.json"),
                    help="the measurements (default: tests/results/fluid-scaling.json)")
    args = ap.parse_args()
    with open(args.scaling) as f:
        scaling = json.load(f)
    official = os.path.abspath(args.scaling) == os.path.join(RESULTS, "fluid-scaling.json")
    v = "ibmDemFoam"
    # calibration: one effective bandwidth for all bytes an exchange moves
    # (sent and copied locally), from the 2-rank runs split in x of the first
    # grid (the pencil exchange alone); the rest are predictions
    g0 = scaling["grids"][0]
    n0 = tuple(g0["cells"])
    x2 = parts(g0["results"][v]["2 ranks, split in x"])
    tx = solve_traffic(n0, 2, (2, 1, 1))
    beta = (tx["bytes sent"] + tx["bytes copied locally"]) / x2["slabs <-> columns"]
    alpha_local = 0.0

    def model(n, P, boxes):
        t = solve_traffic(n, P, boxes)
        return ((t["bytes copied locally"] + t["bytes sent"]) / beta
                + t["messages"] * alpha_local)

    checks = []
    for g in scaling["grids"]:
        n = tuple(g["cells"])
        for label, P, boxes in (("1 rank", 1, (1, 1, 1)), ("2 ranks, split in x", 2, (2, 1, 1)),
                                ("2 ranks, split in y", 2, (1, 2, 1))):
            pm = parts(g["results"][v][label])
            meas = pm.get("boxes <-> slabs", 0) + pm.get("slabs <-> columns", 0)
            pred = model(n, P, boxes)
            tr = solve_traffic(n, P, boxes)
            checks.append({
                "grid": list(n), "configuration": label,
                "per solve": {k: fig(val, "bytes" if "bytes" in k else "1") for k, val in tr.items()},
                "per step (Crank-Nicolson, 12 solves)": {
                    "bytes sent": fig(12 * tr["bytes sent"], "bytes"),
                    "messages": fig(12 * tr["messages"], "1"),
                    "halo bytes sent": fig(halo_traffic(n, boxes)["bytes sent"], "bytes"),
                    "halo messages": fig(halo_traffic(n, boxes)["messages"], "1")},
                "exchange time per solve, model": fig(pred, "s"),
                "exchange time per solve, measured (rank 0)": fig(meas, "s"),
                "model / measured": fig(pred / meas if meas else None, "1"),
                "used for calibration": g is g0 and label == "2 ranks, split in x",
            })

    # TO1: compute from this machine's least disturbed 1-rank time per
    # cell-step of the large grid (no exchanges: its box is its slab), scaled
    # by the cluster's memory bandwidth per core
    n, P = TO1["cells"], TO1["ranks"]
    cells = n[0] * n[1] * n[2]
    big = scaling["grids"][-1]
    cpn = CLUSTER["cores per node"]
    node_share = CLUSTER["injection bandwidth per node (GB/s)"] * 1e9 / cpn
    local_bw = 1e9 * CLUSTER["local copy bandwidth per core (GB/s)"]

    def project(boxes, solves, ns):
        compute = ns * 1e-9 * cells / P / CLUSTER[
            "memory bandwidth per core relative to this machine's 1-core run"]
        tr = solve_traffic(n, P, boxes)
        halo = halo_traffic(n, boxes)
        layer = tr.get("layer bytes sent", 0.0)
        transpose = tr["bytes sent"] - layer
        if "pencil group" in tr:
            # a group's exchange stays on its node when the group fits one;
            # the layer partners are G ranks apart
            G = tr["pencil group"]
            off_t = max(0.0, 1 - cpn / G)
            off_l = 1.0 if G >= cpn else max(0.0, 1 - cpn / G / boxes[1])
        else:
            off_t, off_l = 1 - cpn / P, 1.0
        comm = (solves * (transpose * off_t + layer * off_l) / node_share
                + solves * (tr["bytes copied locally"] + transpose * (1 - off_t)) / local_bw
                + (solves * tr["messages"] + halo["messages"]) * CLUSTER["latency per message (s)"]
                + halo["bytes sent"] / node_share)
        return {
            "processor boxes": list(boxes),
            "path": ("slab" if boxes[0] > 1 and boxes[2] > 1 else
                     "pencil, split in x and y, groups of %d" % (P // boxes[1])),
            "per rank per step: transpose bytes sent": fig(solves * transpose, "bytes"),
            "per rank per step: layer solve bytes sent": fig(solves * layer, "bytes"),
            "per rank per step: exchange messages": fig(solves * tr["messages"], "1"),
            "per rank per step: halo bytes sent": fig(halo["bytes sent"], "bytes"),
            "per rank per step: halo messages": fig(halo["messages"], "1"),
            "compute per step": fig(compute, "s"),
            "communication per step": fig(comm, "s"),
            "time per step": fig(compute + comm, "s"),
            "communication share": fig(comm / (compute + comm), "1"),
        }

    proj = {}
    for var, solves in SOLVES_PER_STEP.items():
        r1 = big["results"][var]["1 rank"]
        ns = 1e9 * min(r1["per repetition"]["value"]) / big["total cells"]
        options = [project(b, solves, ns) for b in TO1["boxes"]]
        best = min(options, key=lambda o: o["time per step"]["value"])
        proj[var] = {"solves per step": solves, "best decomposition": best,
                     "all decompositions": options}
    report = {
        "model": " ".join(__doc__.split("\n\n")[1].split()) + " " + " ".join(
            __doc__.split("\n\n")[2].split()),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "project commit": git_commit(),
        "measurements": "%s of %s" % (os.path.relpath(args.scaling, PROJECT), scaling["date"]),
        "calibration": {"effective bandwidth of an exchange (bytes sent + copied locally "
                        "per second), 2 ranks split in x, first grid": fig(beta / 1e9, "GB/s")},
        "checks against the measurements": checks,
        "TO1 projection": {
            "grid": list(n), "ranks": P,
            "assumed cluster": CLUSTER,
            "note": "compute from this machine's least disturbed 1-rank run of the largest "
                    "grid, scaled by the cluster's memory bandwidth per core; slab path: only "
                    "%d of the %d ranks own a y-plane" % (min(n[1], P), P),
            "results": proj,
        },
    }
    write_json(os.path.join(RESULTS, "fluid-costmodel.json") if official else
               os.path.join(PROJECT, "tests", "work", "benchmarks", "fluid-costmodel.json"),
               report)
    for c in checks:
        print("%-12s %-22s model %.3f ms measured %.3f ms" % (
            "x".join(map(str, c["grid"])), c["configuration"],
            1e3 * c["exchange time per solve, model"]["value"],
            1e3 * c["exchange time per solve, measured (rank 0)"]["value"]))
    for var, p in proj.items():
        for o in p["all decompositions"]:
            print("TO1 %-20s %-12s %.3f s/step, communication %.0f%%" % (
                var, "x".join(map(str, o["processor boxes"])), o["time per step"]["value"],
                100 * o["communication share"]["value"]))


if __name__ == "__main__":
    main()
