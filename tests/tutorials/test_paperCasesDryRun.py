# SPDX-License-Identifier: GPL-3.0-or-later
"""The dry run of the paper's full-scale set-ups (tutorials/ibmDemFoam/LC1
and TO1, ./Allrun -dryRun): it writes every stage's dictionaries, meshes
and runs nothing, and its summary has the set-up of Kidanemariam & Uhlmann
(2014), table 1 (domain, D/dx, particles, H/D, Re_b, Ga, density ratio).
A broken dictionary (a decomposition whose boxes do not make
numberOfSubdomains, method scotch, a mesh block that is not the domain's
grid, a syntax error, a keyword lost) stops it with a message naming the dictionary, the keyword and what
is allowed.  Seconds."""
import json
import os
import subprocess

from testlib import foamcase as fc  # noqa: E402

TUTORIALS = os.path.join(fc.PROJECT, "tutorials", "ibmDemFoam")
WORK = os.path.join(fc.WORK, "paperDryRun")

# Kidanemariam & Uhlmann (2014), table 1: L/D, D/dx, N_p, H/D, Re_b, Ga, rho_p/rho_f
TABLE1 = {
    "LC1": ((307.2, 76.8, 12.8), 10, 79073, 26.92, 700, 2.42, 2.5),
    "TO1": ((307.2, 38.4, 76.8), 10, 263412, 25.05, 6022, 28.37, 2.5),
}


def dry_run(case, *args):
    return subprocess.run(["./Allrun", "-dryRun"] + list(args), cwd=case, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)


def edit(case, rel, old, new):
    path = os.path.join(case, rel)
    text = open(path).read()
    assert old in text, (rel, old)
    os.remove(path)   # a link into paperCases: write a file of the case's own
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def main():
    check = fc.Check("paperCasesDryRun")
    fc.copy_tutorial(os.path.join(TUTORIALS, "paperCases"), os.path.join(WORK, "paperCases"))
    for name, (L, res, N, H, Re, Ga, rho) in TABLE1.items():
        case = os.path.join(WORK, name)
        own = fc.copy_tutorial(os.path.join(TUTORIALS, name), case)
        proc = dry_run(case)
        print("  %s ./Allrun -dryRun:\n    %s" % (name, proc.stdout.strip().replace("\n", "\n    ")))
        check.that(proc.returncode == 0, "%s: the dry run passes" % name)
        if proc.returncode:
            continue
        s = json.load(open(os.path.join(case, "dryRun", "summary.json")))
        m = s["mesh"]
        cells = [round(l * res) for l in L]
        check.that(all(abs(a - b) < 1e-9 for a, b in zip(m["L [D]"], L)),
                   "%s: domain %s D (table 1 %s)" % (name, m["L [D]"], L))
        check.that(m["D/dx"] == res and m["cells per direction"] == cells
                   and m["cells"] == cells[0] * cells[1] * cells[2],
                   "%s: grid %s = %d cells (table 1: D/dx %d over the domain)"
                   % (name, m["cells per direction"], m["cells"], res))
        check.that(s["bed stage (demFoam)"]["particles"] == N,
                   "%s: %d particles (table 1 %d)" % (name, s["bed stage (demFoam)"]["particles"], N))
        p = s["physics"]
        check.that((p["H/D (design)"], p["Re_b"], p["Ga"], p["density ratio"]) == (H, Re, Ga, rho),
                   "%s: H/D %g, Re_b %g, Ga %g, density ratio %g (table 1 %g %g %g %g)"
                   % (name, p["H/D (design)"], p["Re_b"], p["Ga"], p["density ratio"], H, Re, Ga, rho))
        # the design bed: L_y less the fluid height (2H closed, H open)
        hb = L[1] - (2 * H if name.startswith("LC") else H)
        check.that(abs(s["bed stage (demFoam)"]["design bed height h_b [D]"] - hb) < 1e-9,
                   "%s: design h_b %.4g D = L_y - fluid height of table 1 (%.4g)"
                   % (name, s["bed stage (demFoam)"]["design bed height h_b [D]"], hb))
        d = s["decomposition"]
        boxes = d["n"][0] * d["n"][1] * d["n"][2]
        check.that(boxes == d["ranks"] and d["method"] in ("simple", "hierarchical")
                   and d["cells per rank"] * d["ranks"] == m["cells"],
                   "%s: %d ranks of %d cells, %s %s" % (name, d["ranks"], d["cells per rank"],
                                                        d["method"], d["n"]))
        mem = d["memory per rank [GiB] (tests/results/rank-memory.json)"]
        check.that(mem is not None and 0.1 < mem < 16,
                   "%s: memory per rank %s GiB, a cluster node's share" % (name, mem))
        for stage, f in s["flow stages (ibmDemFoam)"].items():
            check.that(f["Courant number"] <= 0.5 + 1e-12 and f["diffusion number"] <= 0.5 + 1e-12
                       and f["steps per write"] >= 35,
                       "%s %s: Co %.3g, Di %.3g, %.0f steps per write" % (
                           name, stage, f["Courant number"], f["diffusion number"], f["steps per write"]))
        left = [f for f in fc.case_tree(case) if not f.startswith("dryRun" + os.sep)]
        extra = sorted(set(left) - set(own))
        check.that(left == own and not os.path.exists(os.path.join(case, "constant", "polyMesh")),
                   "%s: nothing meshed or written in the case but dryRun/ (left over: %s)"
                   % (name, extra or "none"))

        # -parallel N: the N x-slabs Allrun writes
        proc = dry_run(case, "-parallel", "64")
        check.that(proc.returncode == 0 and "decomposeParDict.64" in proc.stdout
                   and "(64 1 1)" in proc.stdout, "%s: -parallel 64 checks 64 x-slabs" % name)

    # broken dictionaries stop it, naming the dictionary, the keyword and the allowed
    case = os.path.join(WORK, "LC1")
    for what, rel, old, new, words in (
            ("boxes that do not make the ranks", "system/decomposeParDict", "n (32 1 8)", "n (32 1 7)",
             ["system/decomposeParDict", "numberOfSubdomains", "256", "224"]),
            ("method scotch", "system/decomposeParDict", "method          simple;", "method          scotch;",
             ["system/decomposeParDict", "method scotch", "simple or hierarchical"]),
            ("a mesh block other than the grid", "system/blockMeshDict", "($nx $ny $nz)",
             "($nx $ny 64)", ["system/blockMeshDict", "3072 x 768 x 128"]),
            ("an unbalanced brace", "system/controlDict", "functions\n{", "functions\n{ {",
             ["system/controlDict", "cannot read", "line"]),
            ("a keyword without its ';'", "system/controlDict", "maxDi           0.5;",
             "maxDi           0.5", ["system/controlDict", "maxDi"])):
        fc.copy_tutorial(os.path.join(TUTORIALS, "LC1"), case)
        dry_run(case)      # a summary of the good set-up, which must not outlive the broken one
        edit(case, rel, old, new)
        proc = dry_run(case)
        missing = [w for w in words if w not in proc.stdout]
        check.that(proc.returncode != 0 and not missing and "Traceback" not in proc.stdout,
                   "%s: refused (exit %d) naming %s%s: %s" % (
                       what, proc.returncode, words, " (missing %s)" % missing if missing else "",
                       proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else ""))
        check.that(not os.path.exists(os.path.join(case, "dryRun", "summary.json")),
                   "%s: no summary left (that of the good set-up removed)" % what)
    check.done()


if __name__ == "__main__":
    main()
