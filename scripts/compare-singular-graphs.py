#!/usr/bin/env python3
"""Compares singular graphs (singularities.vtp of `metricfields run`) in numbers: counts, length,
where the curves lie (Hausdorff distances between the curve sets), and symmetry under quarter
turns about a vertical axis. Used for docs/adaptive.md (uniform against adaptive runs).

    /usr/bin/python3 scripts/compare-singular-graphs.py A.vtp [B.vtp ...] [--reference R.vtp]
        [--quarter-turn] [--centre X Y] [--tolerance T] [--spacing S]

For every graph: curves by type (v3 / v5 / half / other), junctions / boundary / interior ends,
geometric length (the Length cell array: the smoothed curves). With --reference: the Hausdorff
distance between the graph's curves and the reference's (both directions: the farthest point of
one set from the other set; the curves are sampled every --spacing) and the share of each set's
length farther than --tolerance from the other. With --quarter-turn: the same between the graph
and its copy turned by 90 degrees about the vertical line through --centre (default 0.5 0.5), the
length of each type per quadrant, and the junctions / boundary ends per quadrant (a symmetric graph
has equal quadrants and distance 0).
"""
import argparse
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

TYPES = {1: "v3", 2: "v5", 3: "half", 5: "other"}
NODES = {0: "junctions", 1: "boundary ends", 2: "interior ends"}


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    if poly.GetNumberOfCells() == 0 and poly.GetNumberOfPoints() == 0:
        sys.exit(f"{path}: no singular graph (missing or empty file)")
    return poly


class Graph:
    def __init__(self, path):
        poly = read(path)
        cd = poly.GetCellData()
        pts = vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetNumberOfPoints() else np.zeros((0, 3))
        node_type = vtk_to_numpy(cd.GetArray("NodeType"))
        ctype = vtk_to_numpy(cd.GetArray("Type"))
        length = vtk_to_numpy(cd.GetArray("Length"))
        self.path = path
        self.nodes = []   # (type, position)
        self.curves = []  # (type, length, points)
        for c in range(poly.GetNumberOfCells()):
            ids = poly.GetCell(c).GetPointIds()
            xyz = pts[[ids.GetId(i) for i in range(ids.GetNumberOfIds())]]
            if node_type[c] >= 0:
                self.nodes.append((int(node_type[c]), xyz[0]))
            else:
                self.curves.append((int(ctype[c]), float(length[c]), xyz))

    def counts(self):
        curves = {t: sum(1 for c in self.curves if c[0] == t) for t in TYPES}
        nodes = {t: sum(1 for n in self.nodes if n[0] == t) for t in NODES}
        return curves, nodes, sum(c[1] for c in self.curves)

    @staticmethod
    def sample_polyline(xyz, spacing):
        """Points along a polyline at most `spacing` apart, each with the length it stands for."""
        pts, weights = [np.zeros((0, 3))], [np.zeros(0)]
        for a, b in zip(xyz[:-1], xyz[1:]):
            seg = np.linalg.norm(b - a)
            n = max(1, int(np.ceil(seg / spacing)))
            t = (np.arange(n) + 0.5) / n
            pts.append(a + np.outer(t, b - a))
            weights.append(np.full(n, seg / n))
        return np.vstack(pts), np.concatenate(weights)

    def samples(self, spacing, transform=None):
        """sample_polyline over every curve (optionally transformed first)."""
        parts = [Graph.sample_polyline(transform(xyz) if transform else xyz, spacing) for _, _, xyz in self.curves]
        if not parts:
            return np.zeros((0, 3)), np.zeros(0)
        return np.vstack([p for p, _ in parts]), np.concatenate([w for _, w in parts])


def nearest(a, b):
    """For each point of a, the distance to the nearest point of b (blocked brute force)."""
    if len(b) == 0:
        return np.full(len(a), np.inf)
    out = np.empty(len(a))
    for s in range(0, len(a), 2048):
        d = ((a[s:s + 2048, None, :] - b[None, :, :]) ** 2).sum(axis=2)
        out[s:s + 2048] = np.sqrt(d.min(axis=1))
    return out


def distances(pa, wa, pb, wb, tolerance):
    """Hausdorff distance of the two sets and each side's length share beyond the tolerance."""
    da, db = nearest(pa, pb), nearest(pb, pa)
    far_a = wa[da > tolerance].sum() / wa.sum() if wa.sum() > 0 else 0.0
    far_b = wb[db > tolerance].sum() / wb.sum() if wb.sum() > 0 else 0.0
    return max(da.max(initial=0), db.max(initial=0)), da.max(initial=0), db.max(initial=0), far_a, far_b


def describe(g):
    curves, nodes, length = g.counts()
    c = " / ".join(str(curves[t]) for t in TYPES)
    n = " / ".join(str(nodes[t]) for t in NODES)
    return f"{g.path}: {len(g.curves)} curves (v3/v5/half/other {c}), junctions/boundary/interior {n}, length {length:.4f}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("graphs", nargs="+")
    p.add_argument("--reference")
    p.add_argument("--quarter-turn", action="store_true")
    p.add_argument("--centre", nargs=2, type=float, default=[0.5, 0.5])
    p.add_argument("--tolerance", type=float, default=1.0 / 64, help="distance for the length shares (default 1/64)")
    p.add_argument("--spacing", type=float, default=1.0 / 512, help="curve sampling (default 1/512)")
    args = p.parse_args()
    ref = Graph(args.reference) if args.reference else None
    if ref:
        print("reference " + describe(ref))
        pr, wr = ref.samples(args.spacing)
    cx, cy = args.centre

    def quarter(xyz):
        # (x, y) -> (cx - (y - cy), cy + (x - cx)): 90 degrees about the vertical line (cx, cy)
        out = xyz.copy()
        out[:, 0] = cx - (xyz[:, 1] - cy)
        out[:, 1] = cy + (xyz[:, 0] - cx)
        return out

    for path in args.graphs:
        g = Graph(path)
        print(describe(g))
        pg, wg = g.samples(args.spacing)
        if ref:
            h, ab, ba, fa, fb = distances(pg, wg, pr, wr, args.tolerance)
            print(f"  vs reference: Hausdorff {h:.4f} (graph->ref {ab:.4f}, ref->graph {ba:.4f}); "
                  f"length farther than {args.tolerance:.4g}: graph {100 * fa:.1f} %, reference {100 * fb:.1f} %")
            # Curve by curve: the reference curve of the same type nearest on average, the
            # Hausdorff distance of the pair and the shift of the mean point.
            for ct, length, xyz in g.curves:
                pc, wc = Graph.sample_polyline(xyz, args.spacing)
                best = None
                for rt, rlength, rxyz in ref.curves:
                    if rt != ct:
                        continue
                    pr1, wr1 = Graph.sample_polyline(rxyz, args.spacing)
                    d = (nearest(pc, pr1) * wc).sum() / wc.sum()
                    if best is None or d < best[0]:
                        best = (d, rlength, pr1, wr1)
                mean = (pc * wc[:, None]).sum(axis=0) / wc.sum()
                line = f"    {TYPES.get(ct, ct)} curve at mean ({mean[0]:.4f}, {mean[1]:.4f}, {mean[2]:.4f}) length {length:.4f}"
                if best is not None:
                    rmean = (best[2] * best[3][:, None]).sum(axis=0) / best[3].sum()
                    hd = max(nearest(pc, best[2]).max(), nearest(best[2], pc).max())
                    line += (f": reference curve at ({rmean[0]:.4f}, {rmean[1]:.4f}, {rmean[2]:.4f}) length "
                             f"{best[1]:.4f}, Hausdorff {hd:.4f}, mean shift {np.linalg.norm(mean - rmean):.4f}")
                print(line)
        if args.quarter_turn:
            pq, wq = g.samples(args.spacing, quarter)
            h, ab, _, fa, _ = distances(pg, wg, pq, wq, args.tolerance)
            print(f"  vs its quarter turn: Hausdorff {h:.4f}; length farther than {args.tolerance:.4g} "
                  f"from the turned copy {100 * fa:.1f} %")
            quad = lambda x: (1 if x[0] >= cx else 0) + (2 if x[1] >= cy else 0)
            # quadrants in turning order: (-,-), (+,-), (+,+), (-,+)
            order = [0, 1, 3, 2]
            for t, name in TYPES.items():
                lengths = np.zeros(4)
                for ct, _, xyz in g.curves:
                    if ct != t:
                        continue
                    for a, b in zip(xyz[:-1], xyz[1:]):
                        lengths[order.index(quad((a + b) / 2))] += np.linalg.norm(b - a)
                if lengths.sum() > 0:
                    print(f"  {name} length per quadrant: " + " / ".join(f"{x:.3f}" for x in lengths))
            for t, name in NODES.items():
                n = np.zeros(4, dtype=int)
                for nt, x in g.nodes:
                    if nt == t:
                        n[order.index(quad(x))] += 1
                if n.sum() > 0:
                    print(f"  {name} per quadrant: " + " / ".join(str(x) for x in n))


if __name__ == "__main__":
    main()
