"""Tables and plots of the discretisation study (docs/discretisation.md) from the CSV files that
benchDiscretisation writes.

    /usr/bin/python3 scripts/plot-discretisation.py DIR [--figures docs/figures]

Reads DIR/accuracy.csv, DIR/effect.csv, DIR/cost.csv (any may be missing); writes
discretisation-accuracy.png, discretisation-effect.png (against the tet-mesh size) and
discretisation-depth.png (against the grid depth) into --figures and the Markdown tables to
DIR/tables.md (also printed).
"""
import argparse
import csv
import math
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCHEMES = ["thesis", "recovered", "centroid", "piecewise-constant", "piecewise-constant-edge"]
COLOURS = {"thesis": "tab:blue", "recovered": "tab:green", "centroid": "tab:orange",
           "piecewise-constant": "tab:red", "piecewise-constant-edge": "tab:purple"}


def rows(path):
    if not os.path.isfile(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def slope(hs, es):
    """Least-squares slope of log e against log h."""
    pts = [(math.log(h), math.log(e)) for h, e in zip(hs, es) if e > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def accuracy(data, figures, out):
    metrics = list(dict.fromkeys(r["metric"] for r in data))
    kinds = list(dict.fromkeys(r["mesh"] for r in data))
    fig, axes = plt.subplots(len(metrics), len(kinds), figsize=(5.2 * len(kinds), 3.6 * len(metrics)),
                             squeeze=False)
    table = ["| metric | mesh | scheme | order axis | order diagonal | mean error axis, finest | "
             "mean error diagonal, finest |", "|---|---|---|---|---|---|---|"]
    for i, m in enumerate(metrics):
        for j, k in enumerate(kinds):
            ax = axes[i][j]
            for s in SCHEMES:
                sel = sorted((r for r in data if r["metric"] == m and r["mesh"] == k and
                              r["scheme"] == s), key=lambda r: int(r["level"]))
                if not sel:
                    continue
                h = [float(r["h"]) for r in sel]
                ea = [float(r["mean_axis"]) for r in sel]
                ed = [float(r["mean_diagonal"]) for r in sel]
                ax.loglog(h, ea, "o-", color=COLOURS[s], label=s + " (axis)")
                ax.loglog(h, ed, "s--", color=COLOURS[s], label=s + " (diagonal)", alpha=0.7)
                last = min(3, len(sel))
                table.append("| %s | %s | %s | %.2f | %.2f | %.2e | %.2e |" % (
                    m, k, s, slope(h[-last:], ea[-last:]), slope(h[-last:], ed[-last:]), ea[-1],
                    ed[-1]))
            ax.set_title("%s, %s mesh" % (m, k))
            ax.set_xlabel("h = (volume / tets)^(1/3)")
            ax.set_ylabel("mean |R - R_exact|_F")
            ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "discretisation-accuracy.png"), dpi=110)
    out.append("### Convergence orders (least-squares slope over the finest three levels)\n")
    out.extend(table)
    out.append("")


def experiments_of(data):
    """(domain, experiment) pairs in study order."""
    return list(dict.fromkeys((r["domain"], r["experiment"]) for r in data))


def meshes_of(data, domain):
    """The domain's meshes, coarse first (by tet count)."""
    sizes = {r["mesh"]: int(r["tets"]) for r in data if r["domain"] == domain}
    return sorted(sizes, key=sizes.get)


def effect(data, figures, out):
    depths = sorted({int(r["depth"]) for r in data})
    schemes = [s for s in SCHEMES if any(r["scheme"] == s for r in data)]
    out.append("### Effect on the frame field (every run)\n")
    out.append("Reference: recovered on the domain's finest mesh at the same depth. Curves: total "
               "(valence 3 / valence 5); ends: on the boundary / inside.\n")
    out.append("| depth | experiment | mesh | tets | scheme | energy | curves (v3 / v5) | "
               "junctions | ends (bnd / int) | length | angle to ref., mean / max (deg) | "
               "run CPU (s) |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in data:
        out.append("| %s | %s | %s | %s | %s | %.0f | %s (%s / %s) | %s | %s / %s | %.2f | "
                   "%.2f / %.0f | %.1f |" % (
                       r["depth"], r["experiment"], r["mesh"], r["tets"], r["scheme"],
                       float(r["energy"]), r["curves"], r["valence3"], r["valence5"],
                       r["junctions"], r["boundary_ends"], r["interior_ends"],
                       float(r["length"]), float(r["mean_angle"]), float(r["max_angle"]),
                       float(r["run_seconds"])))
    out.append("")
    # Convergence under grid refinement: the graph on each domain's finest mesh per depth.
    out.append("### The singular graph under grid refinement (finest mesh of each domain)\n")
    out.append("Per depth: curves / junctions / ends (all) / length.\n")
    out.append("| experiment | scheme | " + " | ".join("depth %d" % d for d in depths) + " |")
    out.append("|---|---|" + "---|" * len(depths))
    for dom, e in experiments_of(data):
        finest = meshes_of(data, dom)[-1]
        for s in schemes:
            cells = []
            for d in depths:
                sel = [r for r in data if r["domain"] == dom and r["experiment"] == e and
                       r["mesh"] == finest and r["scheme"] == s and int(r["depth"]) == d]
                cells.append("%s / %s / %d / %.2f" % (
                    sel[0]["curves"], sel[0]["junctions"],
                    int(sel[0]["boundary_ends"]) + int(sel[0]["interior_ends"]),
                    float(sel[0]["length"])) if sel else "")
            out.append("| %s (%s) | %s | %s |" % (e, finest, s, " | ".join(cells)))
    out.append("")
    # Convergence under mesh refinement: mean angle to the reference per depth.
    out.append("### Mean frame angle to the reference (deg) under mesh refinement\n")
    for dom, e in experiments_of(data):
        meshes = meshes_of(data, dom)
        out.append("| %s, depth | scheme | %s |" % (e, " | ".join(meshes)))
        out.append("|---|---|" + "---|" * len(meshes))
        for d in depths:
            for s in schemes:
                cells = []
                for m in meshes:
                    sel = [r for r in data if r["domain"] == dom and r["experiment"] == e and
                           r["mesh"] == m and r["scheme"] == s and int(r["depth"]) == d]
                    cells.append("%.2f" % float(sel[0]["mean_angle"]) if sel else "")
                out.append("| %d | %s | %s |" % (d, s, " | ".join(cells)))
        out.append("")
    pairs = experiments_of(data)
    if not pairs:
        return
    # Figure 1: against the mesh size at the finest depth: mean angle to the reference (top),
    # singular curves (bottom).
    deepest = depths[-1]
    fig, axes = plt.subplots(2, len(pairs), figsize=(3.4 * len(pairs), 6.2), squeeze=False)
    for j, (dom, e) in enumerate(pairs):
        for s in schemes:
            sel = sorted((r for r in data if r["domain"] == dom and r["experiment"] == e and
                          r["scheme"] == s and int(r["depth"]) == deepest),
                         key=lambda r: int(r["tets"]))
            if not sel:
                continue
            tets = [int(r["tets"]) for r in sel]
            # the reference itself (angle 0) is left out
            other = [r for r in sel if float(r["max_angle"]) > 0]
            axes[0][j].semilogx([int(r["tets"]) for r in other],
                                [float(r["mean_angle"]) for r in other], "o-", color=COLOURS[s],
                                label=s)
            axes[1][j].semilogx(tets, [int(r["curves"]) for r in sel], "o-", color=COLOURS[s],
                                label=s)
        axes[0][j].set_title("%s (%s)" % (e, dom), fontsize=9)
        axes[1][j].set_xlabel("tets")
        for a in axes[:, j]:
            a.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("mean angle to reference (deg)")
    axes[1][0].set_ylabel("singular curves")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("depth %d: against the tet-mesh size (reference: recovered on the finest mesh)"
                 % deepest, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "discretisation-effect.png"), dpi=100)
    # Figure 2: against the grid depth on each domain's finest mesh: curves (top), length (bottom).
    fig, axes = plt.subplots(2, len(pairs), figsize=(3.4 * len(pairs), 6.2), squeeze=False)
    for j, (dom, e) in enumerate(pairs):
        finest = meshes_of(data, dom)[-1]
        for s in schemes:
            sel = sorted((r for r in data if r["domain"] == dom and r["experiment"] == e and
                          r["scheme"] == s and r["mesh"] == finest),
                         key=lambda r: int(r["depth"]))
            if not sel:
                continue
            d = [int(r["depth"]) for r in sel]
            axes[0][j].plot(d, [int(r["curves"]) for r in sel], "o-", color=COLOURS[s], label=s)
            axes[1][j].plot(d, [float(r["length"]) for r in sel], "o-", color=COLOURS[s],
                            label=s)
        axes[0][j].set_title("%s (%s)" % (e, finest), fontsize=9)
        axes[1][j].set_xlabel("grid depth")
        for a in axes[:, j]:
            a.set_xticks(depths)
            a.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("singular curves")
    axes[1][0].set_ylabel("total curve length")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("the singular graph under grid refinement (finest mesh of each domain)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "discretisation-depth.png"), dpi=100)


def cost(data, out):
    out.append("### CPU time of the rotation coefficients (all threads)\n")
    groups = defaultdict(dict)
    for r in data:
        groups[(r["experiment"], r["mesh"], r["tets"], r["depth"])][r["scheme"]] = float(
            r["coefficient_seconds"])
    out.append("| experiment | mesh | tets | depth | " + " | ".join(SCHEMES) + " |")
    out.append("|---|---|---|---|" + "---|" * len(SCHEMES))
    for key, by in groups.items():
        out.append("| %s | %s | %s | %s | " % key + " | ".join(
            "%.2f s" % by[s] if s in by else "" for s in SCHEMES) + " |")
    out.append("")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--figures", default=os.path.join(os.path.dirname(__file__), "..", "docs",
                                                          "figures"))
    args = parser.parse_args()
    out = []
    acc = rows(os.path.join(args.dir, "accuracy.csv"))
    if acc:
        accuracy(acc, args.figures, out)
    eff = rows(os.path.join(args.dir, "effect.csv"))
    if eff:
        effect(eff, args.figures, out)
    cst = rows(os.path.join(args.dir, "cost.csv"))
    if cst:
        cost(cst, out)
    text = "\n".join(out)
    with open(os.path.join(args.dir, "tables.md"), "w") as f:
        f.write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
