"""Tables and plots of the discretisation study (docs/discretisation.md) from the CSV files that
benchDiscretisation writes.

    /usr/bin/python3 scripts/plot-discretisation.py DIR [--figures docs/figures]

Reads DIR/accuracy.csv, DIR/effect.csv, DIR/cost.csv (any may be missing); writes
discretisation-accuracy.png and discretisation-effect.png into --figures and the Markdown tables
to DIR/tables.md (also printed).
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


def effect(data, figures, out):
    out.append("### Effect on the frame field\n")
    out.append("| domain | experiment | mesh | tets | scheme | energy | curves (v3 / v5) | length | "
               "angle to reference, mean / max (deg) | coefficients (s) |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in data:
        out.append("| %s | %s | %s | %s | %s | %.1f | %s (%s / %s) | %.3f | %.2f / %.1f | %.2f |" % (
            r["domain"], r["experiment"], r["mesh"], r["tets"], r["scheme"], float(r["energy"]),
            r["curves"], r["valence3"], r["valence5"], float(r["length"]), float(r["mean_angle"]),
            float(r["max_angle"]), float(r["coefficient_seconds"])))
    out.append("")
    cube = [r for r in data if r["domain"] == "cube"]
    experiments = list(dict.fromkeys(r["experiment"] for r in cube))
    if not experiments:
        return
    fig, axes = plt.subplots(2, len(experiments), figsize=(4.2 * len(experiments), 6.4),
                             squeeze=False)
    for j, e in enumerate(experiments):
        for s in SCHEMES:
            sel = [r for r in cube if r["experiment"] == e and r["scheme"] == s]
            tets = [int(r["tets"]) for r in sel]
            axes[0][j].semilogx(tets, [float(r["mean_angle"]) for r in sel], "o-",
                                color=COLOURS[s], label=s)
            axes[1][j].semilogx(tets, [int(r["curves"]) for r in sel], "o-", color=COLOURS[s],
                                label=s)
        axes[0][j].set_title(e)
        axes[0][j].set_ylabel("mean angle to reference (deg)")
        axes[1][j].set_ylabel("singular curves")
        axes[1][j].set_xlabel("tets")
        for a in axes[:, j]:
            a.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "discretisation-effect.png"), dpi=110)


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
