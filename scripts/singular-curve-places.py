#!/usr/bin/env python3
"""Where the singular curves of a field lie on a part with sharp features (docs/sharp-features.md,
"Why depth 5 adds curves on fandisk"). RUN is a `metricfields run` folder (mesh.vtu, frames.vti,
features.vtp, singularities.vtp); CURVES.vtp a singular graph (`run`'s or `singularities` on
tets).

    /usr/bin/python3 scripts/singular-curve-places.py ends RUN
        per curve its length by place (within h of a feature edge, within h of the surface,
        farther), and per boundary end the Constraint of the voxel holding it and the nearest
        feature (convex or concave edge with its dihedral, within 1.5 h; else smooth)
    /usr/bin/python3 scripts/singular-curve-places.py pins RUN
        feature corners, bends (two feature edges meeting more than 30 degrees off straight) and
        voxels whose box holds two feature edges more than 30 degrees apart, and how near the
        boundary ends come to them
    /usr/bin/python3 scripts/singular-curve-places.py regions --box NAME X0 X1 Y0 Y1 Z0 Z1
        [--box ...] CURVES.vtp...
        curves (a curve counts for the box holding most of its points; "rest" otherwise), their
        raw and smoothed lengths (cell arrays RawLength, Length) and the boundary ends per box
    /usr/bin/python3 scripts/singular-curve-places.py surface-distance RUN --box NAME X0 X1 Y0
        Y1 Z0 Z1 [--box ...]
        distance of the graph's curve points inside each box to the boundary surface (median,
        10th and 90th percentiles, absolute and in voxels h)
    /usr/bin/python3 scripts/singular-curve-places.py mesh-stats MESH.mesh [H...]
        edge lengths of a Medit tet mesh (all and boundary), and per voxel size H the mean edge
        over H and the tets per inside voxel
    /usr/bin/python3 scripts/singular-curve-places.py alignment [--row] MESH.mesh FIELD.fra...
        how well a per-tet field is aligned with the boundary, as a hex mesher needs it: per
        boundary face the angle between its normal and the nearest normal F_j x F_k of a plane of
        two frame vectors of its tet (the nearest frame vector when A = I); area-weighted mean,
        90th percentile, share of the area more than 10 degrees off
        (--row: "MEAN / P90" only, for scripts/tet-field-table.sh;
        --plot OUT.png: the share of the boundary area within each angle, one curve per field,
        --label NAME once per field for the legend)
"""
import argparse
import collections
import math

import numpy as np
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkCellLocator, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLPolyDataReader,
                                 vtkXMLUnstructuredGridReader)

BOUNDARY_END = 1  # NodeType of a curve end on the boundary (vtkMFSingularities)


def read(cls, path):
    reader = cls()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def locator(data):
    loc = vtkCellLocator()
    loc.SetDataSet(data)
    loc.BuildLocator()
    return loc


def nearest(loc, p):
    """Distance from p to the located cells and the nearest cell's id."""
    closest = [0.0, 0.0, 0.0]
    cell, sub, d2 = reference(0), reference(0), reference(0.0)
    loc.FindClosestPoint(list(p), closest, cell, sub, d2)
    return math.sqrt(d2.get()), int(cell.get())


def surface_of(run):
    gf = vtkGeometryFilter()
    gf.SetInputData(read(vtkXMLUnstructuredGridReader, run + "/mesh.vtu"))
    gf.Update()
    return gf.GetOutput()


def graph_parts(graph):
    """(curves, ends): curves as (valence, points, raw length, length); boundary end points."""
    cd = graph.GetCellData()
    curves, ends = [], []
    for c in range(graph.GetNumberOfCells()):
        cell = graph.GetCell(c)
        pts = np.array([graph.GetPoint(cell.GetPointId(i)) for i in range(cell.GetNumberOfPoints())])
        if len(pts) == 1:
            if int(cd.GetArray("NodeType").GetValue(c)) == BOUNDARY_END:
                ends.append(pts[0])
        else:
            curves.append((int(cd.GetArray("Valence").GetValue(c)), pts,
                           cd.GetArray("RawLength").GetValue(c), cd.GetArray("Length").GetValue(c)))
    return curves, ends


def features_of(run):
    """Feature lines as a polydata, their (kind, dihedral), corner points."""
    fe = read(vtkXMLPolyDataReader, run + "/features.vtp")
    kind, dihedral = fe.GetCellData().GetArray("FeatureKind"), fe.GetCellData().GetArray("Dihedral")
    lines, cells, info, corners = vtkPolyData(), vtkCellArray(), [], []
    lines.SetPoints(fe.GetPoints())
    for c in range(fe.GetNumberOfCells()):
        cell = fe.GetCell(c)
        if int(kind.GetValue(c)) == 5:
            corners.append(np.array(fe.GetPoint(cell.GetPointId(0))))
        else:
            cells.InsertNextCell(cell.GetPointIds())
            info.append((int(kind.GetValue(c)), dihedral.GetValue(c)))
    lines.SetLines(cells)
    return fe, lines, info, np.array(corners).reshape(-1, 3)


def summary(run, graph, h):
    fd = graph.GetFieldData()
    value = lambda name: fd.GetArray(name).GetValue(0)  # noqa: E731
    print("%s: h %.4g, %d curves (v3 %d, v5 %d, other %d), %d junctions, %d boundary ends, length "
          "%.4g (raw %.4g)" % (run, h, value("NumberOfCurves"), value("Valence3Curves"),
                               value("Valence5Curves"), value("OtherCurves"), value("Junctions"),
                               value("BoundaryEnds"), value("TotalLength"), value("TotalRawLength")))


def ends(args):
    run = args.run
    graph = read(vtkXMLPolyDataReader, run + "/singularities.vtp")
    image = read(vtkXMLImageDataReader, run + "/frames.vti")
    h = image.GetSpacing()[0]
    _, lines, info, corners = features_of(run)
    floc, sloc = locator(lines), locator(surface_of(run))
    summary(run, graph, h)
    curves, end_points = graph_parts(graph)
    place_length = collections.Counter()
    for i, (valence, pts, raw, length) in enumerate(curves):
        per = collections.Counter()
        for a, b in zip(pts[:-1], pts[1:]):
            m = 0.5 * (a + b)
            if nearest(floc, m)[0] < h:
                per["feature"] += np.linalg.norm(b - a)
            elif nearest(sloc, m)[0] < h:
                per["surface"] += np.linalg.norm(b - a)
            else:
                per["interior"] += np.linalg.norm(b - a)
        place_length.update(per)
        total = sum(per.values())
        print("  curve %d valence %d length %.3g (%s), from %s to %s" % (
            i, valence, length, ", ".join("%s %.0f %%" % (k, 100 * v / total) for k, v in per.items()),
            np.round(pts[0], 2), np.round(pts[-1], 2)))
    total = sum(place_length.values())
    print("  length by place: " + ", ".join("%s %.3g (%.0f %%)" % (k, place_length[k], 100 * place_length[k] / total)
                                           for k in ("feature", "surface", "interior")))
    constraint = image.GetPointData().GetArray("Constraint")
    kinds = collections.Counter()
    for p in end_points:
        df, f = nearest(floc, p)
        ds = nearest(sloc, p)[0]
        dc = np.min(np.linalg.norm(corners - p, axis=1)) if len(corners) else math.inf
        pid = image.FindPoint(list(p))
        c = int(constraint.GetValue(pid)) if pid >= 0 else -1
        if dc < 1.5 * h:
            where = "corner"
        elif df < 1.5 * h:
            where = "%s %.0f" % ("convex" if info[f][0] == 1 else "concave", info[f][1])
        else:
            where = "smooth"
        kinds[(where, c)] += 1
        print("  end at %s: %.2f h from the surface, %.2f h from a feature edge, %.2f h from a "
              "corner: %s, Constraint %d" % (np.round(p, 2), ds / h, df / h, dc / h, where, c))
    print("  ends by place and Constraint (0 outside, 1 interior, 2 aligned, 3 fixed): " +
          ", ".join("%s / %d: %d" % (k[0], k[1], v) for k, v in sorted(kinds.items())))


def pins(args):
    run = args.run
    graph = read(vtkXMLPolyDataReader, run + "/singularities.vtp")
    image = read(vtkXMLImageDataReader, run + "/frames.vti")
    h, origin = image.GetSpacing()[0], np.array(image.GetOrigin())
    fe, _, _, corners = features_of(run)
    kind = fe.GetCellData().GetArray("FeatureKind")
    directions = collections.defaultdict(list)
    in_voxel = collections.defaultdict(list)
    cos30 = math.cos(math.radians(30))
    for c in range(fe.GetNumberOfCells()):
        if int(kind.GetValue(c)) == 5:
            continue
        a, b = fe.GetCell(c).GetPointId(0), fe.GetCell(c).GetPointId(1)
        pa, pb = np.array(fe.GetPoint(a)), np.array(fe.GetPoint(b))
        d = (pb - pa) / np.linalg.norm(pb - pa)
        directions[a].append(d)
        directions[b].append(-d)
        steps = max(1, int(math.ceil(np.linalg.norm(pb - pa) / (0.25 * h))))
        for t in np.linspace(0, 1, steps + 1):
            in_voxel[tuple(np.round((pa + t * (pb - pa) - origin) / h).astype(int))].append(d)
    bends = [np.array(fe.GetPoint(v)) for v, ds in directions.items()
             if len(ds) == 2 and np.dot(ds[0], -ds[1]) < cos30]
    two = [origin + h * np.array(ijk) for ijk, ds in in_voxel.items()
           if any(abs(np.dot(ds[i], ds[j])) < cos30 for i in range(len(ds)) for j in range(i))]
    _, end_points = graph_parts(graph)

    def distances(targets):
        if not len(targets):
            return [math.inf] * len(end_points)
        t = np.array(targets)
        return [np.min(np.linalg.norm(t - p, axis=1)) / h for p in end_points]

    print("%s: h %.4g; %d corners, %d bends, %d voxels holding two feature edges more than 30 "
          "degrees apart; %d boundary ends" % (run, h, len(corners), len(bends), len(two), len(end_points)))
    for name, targets in (("corner", corners), ("bend", bends), ("two-edge voxel", two)):
        d = distances(targets)
        print("  ends within 2 h of a %s: %d (nearest %.1f h)" % (name, sum(x < 2 for x in d), min(d)))


def boxes(specs):
    return [(s[0], [float(x) for x in s[1:]]) for s in specs or []]


def box_of(p, bx):
    for name, b in bx:
        if b[0] < p[0] < b[1] and b[2] < p[1] < b[3] and b[4] < p[2] < b[5]:
            return name
    return "rest"


def regions(args):
    bx = boxes(args.box)
    names = [name for name, _ in bx] + ["rest"]
    for path in args.curves:
        curves, end_points = graph_parts(read(vtkXMLPolyDataReader, path))
        count, raw, smooth, ends_in = (collections.Counter() for _ in range(4))
        for _, pts, r, length in curves:
            where = collections.Counter(box_of(p, bx) for p in pts).most_common(1)[0][0]
            count[where] += 1
            raw[where] += r
            smooth[where] += length
        for p in end_points:
            ends_in[box_of(p, bx)] += 1
        print(path)
        for name in names + ["total"]:
            pick = (lambda c: sum(c.values())) if name == "total" else (lambda c: c[name])
            print("  %-8s curves %3d, raw length %6.3g, smoothed %6.3g, boundary ends %3d" % (
                name, pick(count), pick(raw), pick(smooth), pick(ends_in)))


def surface_distance(args):
    run = args.run
    graph = read(vtkXMLPolyDataReader, run + "/singularities.vtp")
    h = read(vtkXMLImageDataReader, run + "/frames.vti").GetSpacing()[0]
    sloc = locator(surface_of(run))
    curves, _ = graph_parts(graph)
    for name, b in boxes(args.box):
        d = np.array([nearest(sloc, p)[0] for _, pts, _, _ in curves for p in pts
                      if box_of(p, [(name, b)]) == name])
        if not len(d):
            print("%s %s: no curve point" % (run, name))
            continue
        print("%s %s: %d curve points, distance to the surface median %.3g (%.2f h), 10th "
              "percentile %.3g, 90th %.3g" % (run, name, len(d), np.median(d), np.median(d) / h,
                                              np.percentile(d, 10), np.percentile(d, 90)))


def read_medit(path):
    words = open(path).read().split()
    points = tets = None
    i = 0
    while i < len(words):
        if words[i] == "Vertices":
            n = int(words[i + 1])
            points = np.array(words[i + 2:i + 2 + 4 * n], float).reshape(n, 4)[:, :3]
            i += 2 + 4 * n
        elif words[i] == "Tetrahedra":
            n = int(words[i + 1])
            tets = np.array(words[i + 2:i + 2 + 5 * n], int).reshape(n, 5)[:, :4] - 1
            i += 2 + 5 * n
        else:
            i += 1
    return points, tets


def mesh_stats(args):
    points, tets = read_medit(args.mesh)
    edges = np.unique(np.sort(np.vstack([tets[:, [a, b]] for a in range(4) for b in range(a + 1, 4)]), 1), axis=0)
    length = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1)
    p0 = points[tets[:, 0]]
    volume = np.abs(np.einsum("ij,ij->i", np.cross(points[tets[:, 1]] - p0, points[tets[:, 2]] - p0),
                              points[tets[:, 3]] - p0)).sum() / 6
    faces, count = np.unique(np.sort(np.vstack([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                                                tets[:, [0, 1, 2]]]), 1), axis=0, return_counts=True)
    boundary = faces[count == 1]
    bedges = np.unique(np.sort(np.vstack([boundary[:, [0, 1]], boundary[:, [1, 2]], boundary[:, [0, 2]]]), 1), axis=0)
    blength = np.linalg.norm(points[bedges[:, 0]] - points[bedges[:, 1]], axis=1)
    print("%s: %d points, %d tets, volume %.4g; edges %d, mean %.4g, median %.4g, 10th percentile "
          "%.4g, 90th %.4g; boundary: %d triangles, edges mean %.4g" % (
              args.mesh, len(points), len(tets), volume, len(edges), length.mean(), np.median(length),
              np.percentile(length, 10), np.percentile(length, 90), len(boundary), blength.mean()))
    for h in args.h:
        print("  h %g: mean edge / h %.2f, tets per inside voxel %.2f" % (h, length.mean() / h,
                                                                          len(tets) * h ** 3 / volume))


def read_fra(path, tets):
    words = open(path).read().split()
    if len(words) < 5 or words[0] != "FRA":
        raise SystemExit("%s: not a .fra file" % path)
    n = int(words[2])
    if n != tets:
        raise SystemExit("%s: %d frames for %d tets" % (path, n, tets))
    return np.array(words[5:5 + 9 * n], float).reshape(n, 3, 3)  # a line per frame vector


def boundary_alignment(points, tets, frames):
    faces = np.vstack([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]])
    owner = np.tile(np.arange(len(tets)), 4)
    _, inverse, count = np.unique(np.sort(faces, 1), axis=0, return_inverse=True, return_counts=True)
    boundary = count[inverse.ravel()] == 1
    faces, owner = faces[boundary], owner[boundary]
    normal = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    area = np.linalg.norm(normal, axis=1)
    normal /= area[:, None]
    # A face is aligned when it is spanned by two frame vectors: its normal along F_j x F_k (in a
    # metric the frame is g-orthonormal, so F_i itself is not along n; with A = I it is).
    F = frames[owner]
    planes = np.stack([np.cross(F[:, 1], F[:, 2]), np.cross(F[:, 2], F[:, 0]), np.cross(F[:, 0], F[:, 1])], 1)
    planes /= np.linalg.norm(planes, axis=2, keepdims=True)
    angle = np.degrees(np.arccos(np.clip(np.abs(np.einsum("fij,fj->fi", planes, normal)).max(1), -1, 1)))
    weight = area / area.sum()
    order = np.argsort(angle)
    p90 = angle[order][min(np.searchsorted(np.cumsum(weight[order]), 0.9), len(order) - 1)]
    return (weight * angle).sum(), p90, 100 * weight[angle > 10].sum(), angle[order], np.cumsum(weight[order])


def alignment(args):
    points, tets = read_medit(args.mesh)
    labels = args.label or []
    if args.plot and labels and len(labels) != len(args.fra):
        raise SystemExit("give one --label per field (%d fields, %d labels)" % (len(args.fra), len(labels)))
    curves = []
    for path in args.fra:
        mean, p90, off, angles, shares = boundary_alignment(points, tets, read_fra(path, len(tets)))
        curves.append((angles, shares, mean))
        if args.row:
            print("%.2f / %.2f" % (mean, p90))
        else:
            print("%s: mean %.2f deg, 90th percentile %.2f deg, %.1f %% of the area more than 10 deg off"
                  % (path, mean, p90, off))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        for k, (angles, shares, mean) in enumerate(curves):
            name = labels[k] if labels else args.fra[k]
            ax.step(np.concatenate([[0], angles]), 100 * np.concatenate([[0], shares]), where="post",
                    label="%s (mean %.2f deg)" % (name, mean))
        ax.set_xscale("symlog", linthresh=0.1)
        ax.set_xlim(0, 90)
        ax.set_ylim(0, 100)
        ax.set_xlabel("angle between a boundary face and its tet's nearest frame plane (deg)")
        ax.set_ylabel("boundary area within that angle (%)")
        ax.set_title(args.mesh.split("/")[-1])
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print("wrote", args.plot)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for name, fn in (("ends", ends), ("pins", pins)):
        p = sub.add_parser(name)
        p.add_argument("run")
        p.set_defaults(fn=fn)
    p = sub.add_parser("regions")
    p.add_argument("--box", nargs=7, action="append", metavar=("NAME", "X0", "X1", "Y0", "Y1", "Z0", "Z1"))
    p.add_argument("curves", nargs="+")
    p.set_defaults(fn=regions)
    p = sub.add_parser("surface-distance")
    p.add_argument("run")
    p.add_argument("--box", nargs=7, action="append", required=True,
                   metavar=("NAME", "X0", "X1", "Y0", "Y1", "Z0", "Z1"))
    p.set_defaults(fn=surface_distance)
    p = sub.add_parser("mesh-stats")
    p.add_argument("mesh")
    p.add_argument("h", nargs="*", type=float)
    p.set_defaults(fn=mesh_stats)
    p = sub.add_parser("alignment")
    p.add_argument("--row", action="store_true")
    p.add_argument("--plot")
    p.add_argument("--label", action="append")
    p.add_argument("mesh")
    p.add_argument("fra", nargs="+")
    p.set_defaults(fn=alignment)
    args = parser.parse_args()
    args.fn(args)


if __name__ == "__main__":
    main()
