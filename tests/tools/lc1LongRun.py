#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reliability run: the reduced LC1 (tutorials/ibmDemFoam/LC1, its 'reduced'
scale: 64 x 128 x 48 cells, 86 particles) for at least --steps coupled steps
(default 20000), twice from the same bed: once in one process
('uninterrupted'), once stopped and restarted --stops times ('restarted',
default 2, at write times evenly spaced, or at the times --stopAt gives
in H/u_b).  Then compares the two (every file of the last
time, the per-step forcing residual and overlap of the logs, the bed
analysis series), counts the particles and records the solver's resident
memory (VmRSS, sampled every 20 s).  Writes tests/results/lc1-long-run.json
when both runs have reached the end.

    nice -n 15 python3 tests/tools/lc1LongRun.py [--steps N] [--stops K | --stopAt H1,H2,..]
        [--work NAME] [--writeInterval H_over_u_b]
    python3 tests/tools/lc1LongRun.py --status [--work NAME]

A trial with fewer steps than 20000 writes its result in its work folder
only (tests/work/NAME, default lc1LongRun).

Restartable: run the same command again and each run goes on from its last
written time (a restart of 'uninterrupted' is recorded as such in the
result).  The two runs go side by side (two processes).  Cases in
tests/work/lc1LongRun/ (the tutorial's stages driven here, so that the
tutorial's own results file is not rewritten).
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time

from testlib import foamcase as fc  # noqa: E402
from testlib import benchutil  # noqa: E402

TUTORIAL = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam")
FULL_STEPS = 20000   # the run the result file is for; shorter trials write in WORK
WORK = os.path.join(fc.WORK, "lc1LongRun")
PAPER = os.path.join(WORK, "paperCases", "paperCase")
WRITE_H = 0.5      # write interval in H/u_b (--writeInterval): the stops fall on writes
RSS_EVERY = 20     # s between memory samples


def arg(name, default):
    return type(default)(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default


def times(case):
    return sorted((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d)
                   and os.path.isdir(os.path.join(case, d))), key=float)


def latest(case):
    t = times(case)
    return float(t[-1]) if t else 0.0


def plan(steps, stops):
    """End time and stop times (D/u_b) for at least `steps` steps of the
    diffusion-limited step h^2/(6 nu) (maxDi 0.5, three directions)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("paperCase", PAPER + ".py")
    pc = importlib.util.module_from_spec(spec)
    cwd = os.getcwd()
    os.chdir(os.path.join(WORK, "base"))
    try:
        spec.loader.exec_module(pc)
        c = pc.Case("reduced")
    finally:
        os.chdir(cwd)
    dt = c.h ** 2 / (6 * c.nu)
    endH = math.ceil(steps * dt / c.H / WRITE_H) * WRITE_H
    stopsH = [round(endH * (k + 1) / (stops + 1) / WRITE_H) * WRITE_H for k in range(stops)]
    if "--stopAt" in sys.argv:
        stopsH = [float(x) for x in arg("--stopAt", "").split(",")]
        if any(abs(s / WRITE_H - round(s / WRITE_H)) > 1e-9 or not 0 < s < endH for s in stopsH):
            sys.exit("lc1LongRun: --stopAt %s: write times (multiples of %g H/u_b) in (0, %g)"
                     % (arg("--stopAt", ""), WRITE_H, endH))
    return c, dt, endH * c.H, [s * c.H for s in stopsH]


def setup():
    """The bed and the flow over it, once, in base/; the two runs copy it."""
    base = os.path.join(WORK, "base")
    if os.path.exists(os.path.join(base, "done")):
        return
    shutil.rmtree(WORK, ignore_errors=True)
    fc.copy_tutorial(os.path.join(TUTORIAL, "paperCases"), os.path.join(WORK, "paperCases"))
    fc.copy_tutorial(os.path.join(TUTORIAL, "LC1"), base)
    p = open(os.path.join(base, "caseParameters")).read()
    p = re.sub(r"(reduced\s*\{[^}]*?writeInterval\s+)[^;]+;", r"\g<1>%g;" % WRITE_H, p)
    open(os.path.join(base, "caseParameters"), "w").write(p)
    env = dict(os.environ, IBMDEM_PROJECT_DIR=fc.PROJECT)
    for cmd, where in (([PAPER, "mesh", "reduced"], base), ([PAPER, "stage", "reduced", "coupled"], base),
                       (["blockMesh"], base), (["blockMesh"], os.path.join(base, "bed")),
                       (["demFoam"], os.path.join(base, "bed"))):
        with open(os.path.join(where, "log.setup-" + os.path.basename(cmd[0])), "a") as log:
            if subprocess.call(cmd, cwd=where, stdout=log, stderr=subprocess.STDOUT, env=env):
                sys.exit("lc1LongRun: %s failed in %s" % (" ".join(cmd), where))
    shutil.copytree(os.path.join(base, "bed", "0", "lagrangian"), os.path.join(base, "0", "lagrangian"))
    with open(os.path.join(base, "log.setup-flow"), "w") as log:
        if subprocess.call([PAPER, "flow", "reduced"], cwd=base, stdout=log,
                           stderr=subprocess.STDOUT, env=env):
            sys.exit("lc1LongRun: paperCase flow failed in %s" % base)
    open(os.path.join(base, "done"), "w").close()


def set_end(case, end):
    path = os.path.join(case, "system", "stage")
    s = re.sub(r"^endTime .*$", "endTime %.17g;" % end, open(path).read(), flags=re.M)
    open(path, "w").write(s)


def rss_kB(pid):
    try:
        for line in open("/proc/%d/status" % pid):
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None


def run_to(case, end, state):
    """ibmDemFoam in case from its latest time to end; a log per
    invocation (log.run-1, log.run-2, ...), VmRSS samples in rss.json."""
    if latest(case) >= end * (1 - 1e-9):
        return
    set_end(case, end)
    k = 1 + len([f for f in os.listdir(case) if f.startswith("log.run-")])
    state.setdefault("invocations", []).append({"log": "log.run-%d" % k, "from": latest(case),
                                                "to": end, "started": time.time()})
    with open(os.path.join(case, "log.run-%d" % k), "w") as log:
        proc = subprocess.Popen(["ibmDemFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
        start = time.time()
        samples = []
        while proc.poll() is None:
            r = rss_kB(proc.pid)
            if r:
                samples.append((round(time.time() - start, 1), r))
            time.sleep(1 if len(samples) < 5 else RSS_EVERY)
    state["invocations"][-1].update(wall=time.time() - start, exit=proc.returncode, rss=samples)
    save_state(case, state)
    if proc.returncode:
        raise RuntimeError("ibmDemFoam failed (exit %d) in %s, log.run-%d" % (proc.returncode, case, k))


def load_state(case):
    path = os.path.join(case, "state.json")
    return json.load(open(path)) if os.path.exists(path) else {}


def save_state(case, state):
    with open(os.path.join(case, "state.json"), "w") as f:
        json.dump(state, f, indent=1)


def drive(name, ends, errors):
    case = os.path.join(WORK, name)
    if not os.path.exists(case):
        shutil.copytree(os.path.join(WORK, "base"), case + ".tmp", symlinks=True)
        os.rename(case + ".tmp", case)
    state = load_state(case)
    try:
        for end in ends:
            run_to(case, end, state)
    except RuntimeError as e:
        errors.append(str(e))


def per_step(case):
    """Per step, in order over the run's logs: (time, residual max, overlap
    max of the step's DEM lines) as the strings the log prints."""
    rows = []
    logs = sorted((f for f in os.listdir(case) if f.startswith("log.run-")),
                  key=lambda f: int(f.split("-")[-1]))
    for log in logs:
        t, ov = None, []
        for line in open(os.path.join(case, log)):
            if line.startswith("Time = "):
                t, ov = line.split()[2], []
            elif line.startswith("DEM: ") and "max overlap/Delta_c" in line:
                ov.append(line.split()[-1])
            elif line.startswith("Immersed boundaries:") and t is not None:
                m = re.search(r"residual \|U_d - U\| max (\S+)", line)
                rows.append((t, m.group(1), max(ov, key=float) if ov else "0"))
    return rows


def files(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for n in names:
            p = os.path.join(root, n)
            out[os.path.relpath(p, folder)] = open(p, "rb").read()
    return out


def cloud_count(case, t):
    text = open(os.path.join(case, t, "lagrangian", "particles", "id")).read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    return int(re.search(r"(\d+)\s*[({]", text).group(1))


def status():
    rows = {}
    for name in ("uninterrupted", "restarted"):
        case = os.path.join(WORK, name)
        if not os.path.isdir(case):
            print("%s: not started" % name)
            continue
        r = rows[name] = per_step(case)
        end = re.search(r"^endTime (\S+);", open(os.path.join(case, "system", "stage")).read(), re.M)
        print("%s: %d steps, t = %s of %s D/u_b, last written %g; largest overlap %s Delta_c, "
              "forcing residual largest %s, last %s u_b" % (
                  name, len(r), r[-1][0] if r else "0", end.group(1) if end else "?", latest(case),
                  max((x[2] for x in r), key=float) if r else "-",
                  max((x[1] for x in r), key=float) if r else "-", r[-1][1] if r else "-"))
    if len(rows) == 2:
        a, b = rows["uninterrupted"], rows["restarted"]
        n = min(len(a), len(b))
        diff = next((i for i in range(n) if a[i] != b[i]), None)
        print("the first %d steps of both: %s" % (n, "identical (time, residual, overlap)" if diff is None
                                                  else "differ first at step %d: %s / %s"
                                                  % (diff + 1, a[diff], b[diff])))


def report(c, dt, end, stops, steps_asked, load0):
    A, B = (os.path.join(WORK, n) for n in ("uninterrupted", "restarted"))
    sa, sb = load_state(A), load_state(B)
    ra, rb = per_step(A), per_step(B)
    first_diff = next((i for i, (x, y) in enumerate(zip(ra, rb)) if x != y), None)
    tEnd = times(A)[-1]
    fa, fb = files(os.path.join(A, tEnd)), files(os.path.join(B, tEnd))
    differ = sorted(k for k in set(fa) | set(fb) if fa.get(k) != fb.get(k))
    series = {}
    for fo in ("bed", "flux", "flow"):
        rows = [{}, {}]     # file name: rows of all its time folders (a restart opens one)
        for k, case in enumerate((A, B)):
            for root, _, names in os.walk(os.path.join(case, "postProcessing", fo)):
                for n in names:
                    rows[k].setdefault(n, set()).update(
                        l for l in open(os.path.join(root, n)) if not l.startswith("#"))
        for n in rows[0]:
            series["%s/%s" % (fo, n)] = {"rows": len(rows[0][n]),
                                         "equal": rows[0][n] == rows[1].get(n)}
    rssA = [s for inv in sa["invocations"] for s in inv["rss"]]
    rssA0 = next((s for s in rssA if s[0] >= 30), rssA[-1])
    wallA = sum(inv["wall"] for inv in sa["invocations"])
    wallB = sum(inv["wall"] for inv in sb["invocations"])
    cpu = [float(x) for x in re.findall(r"^ExecutionTime = (\S+) s",
                                        open(os.path.join(A, sa["invocations"][-1]["log"])).read(), re.M)]
    n0, nEnd = cloud_count(A, "0"), cloud_count(A, tEnd)
    fig = benchutil.fig
    out = {
        "what": "reliability run: the reduced LC1 (64 x 128 x 48 cells, D/dx 10, 86 particles, "
                "mode coupled) for %d coupled steps, uninterrupted and stopped and restarted "
                "%d times (at t = %s D/u_b), from the same bed" % (
                    len(ra), len(stops), ", ".join("%g" % s for s in stops)),
        "command": "nice -n 15 python3 tests/tools/lc1LongRun.py --steps %d %s%s%s" % (
            steps_asked, "--stopAt " + ",".join("%g" % (s / c.H) for s in stops)
            if "--stopAt" in sys.argv else "--stops %d" % len(stops), "" if os.path.basename(WORK) == "lc1LongRun"
            else " --work " + os.path.basename(WORK),
            "" if WRITE_H == 0.5 else " --writeInterval %g" % WRITE_H),
        "write interval": fig(WRITE_H, "H/u_b"),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": benchutil.machine(load0),
        "cores used": "1 per run, the two runs side by side on a shared machine (loaded times)",
        "cases": fc.project_path(WORK),
        "steps": {"uninterrupted": len(ra), "restarted": len(rb)},
        "simulated time": fig(float(tEnd), "D/u_b (%.4g H/u_b)" % (float(tEnd) / c.H)),
        "invocations of the uninterrupted run": len(sa["invocations"]),
        "invocations of the restarted run": len(sb["invocations"]),
        "per-step residual and overlap identical (log strings, 17 digits)":
            first_diff is None and len(ra) == len(rb),
        "first step that differs": None if first_diff is None else {
            "step": first_diff + 1, "uninterrupted": ra[first_diff], "restarted": rb[first_diff]},
        "files of the last time that differ": differ,
        "files of the last time compared": len(fa),
        "bed analysis series equal": series,
        "particles": {"at the start": n0, "at the end": nEnd,
                      "restarted run at the end": cloud_count(B, tEnd)},
        "largest overlap": fig(max(float(r[2]) for r in ra), "Delta_c (DEM max overlap/Delta_c)"),
        "forcing residual max |U_d - U|": {
            "largest": fig(max(float(r[1]) for r in ra), "u_b"),
            "last": fig(float(ra[-1][1]), "u_b"),
            "mean": fig(sum(float(r[1]) for r in ra) / len(ra), "u_b")},
        "resident memory (VmRSS) of the uninterrupted run": {
            "start (first sample after 30 s: the set-up and first steps done)":
                fig(rssA0[1], "kB at %g s" % rssA0[0]),
            "last sample": fig(rssA[-1][1], "kB at %g s" % rssA[-1][0]),
            "largest": fig(max(s[1] for s in rssA), "kB"), "samples": len(rssA),
            "growth from the start to the end": fig(rssA[-1][1] - rssA0[1], "kB")},
        "wall time": {"uninterrupted": fig(wallA, "s"), "restarted": fig(wallB, "s")},
        "CPU time of the uninterrupted run": fig(cpu[-1] if cpu else None, "s (its last invocation)"),
        "time step (diffusion limit h^2/(6 nu))": fig(dt, "D/u_b"),
    }
    result = os.path.join(fc.PROJECT, "tests", "results", "lc1-long-run.json") \
        if steps_asked >= FULL_STEPS else os.path.join(WORK, "lc1-long-run.json")
    benchutil.write_json(result, out)
    print(json.dumps({k: out[k] for k in ("steps", "per-step residual and overlap identical "
                                          "(log strings, 17 digits)", "files of the last time that differ",
                                          "particles", "largest overlap", "wall time")}, indent=1))
    print("Written: %s" % fc.project_path(result))


def main():
    global WORK, PAPER, WRITE_H
    WRITE_H = arg("--writeInterval", WRITE_H)
    WORK = os.path.join(fc.WORK, arg("--work", "lc1LongRun"))
    PAPER = os.path.join(WORK, "paperCases", "paperCase")
    if "--status" in sys.argv:
        return status()
    steps, stops = arg("--steps", 20000), arg("--stops", 2)
    if "--stopAt" in sys.argv:
        stops = len(arg("--stopAt", "").split(","))
    load0 = os.getloadavg()
    setup()
    c, dt, end, stopTimes = plan(steps, stops)
    print("lc1LongRun: %d+ steps of %.6g D/u_b: end %.6g D/u_b (%.4g H/u_b), stops at %s"
          % (steps, dt, end, end / c.H, " ".join("%g" % s for s in stopTimes)))
    errors = []
    threads = [threading.Thread(target=drive, args=("uninterrupted", [end], errors)),
               threading.Thread(target=drive, args=("restarted", stopTimes + [end], errors))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        sys.exit("lc1LongRun: " + "; ".join(errors))
    report(c, dt, end, stopTimes, steps, load0)


if __name__ == "__main__":
    main()
