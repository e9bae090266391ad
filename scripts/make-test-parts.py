"""Writes the sharp-feature test parts of docs/sharp-features.md as OFF surfaces.

    /usr/bin/python3 scripts/make-test-parts.py gear OUT.off [teeth] [root_radius] [tip_radius] [height]
    /usr/bin/python3 scripts/make-test-parts.py rotated-box OUT.off
    /usr/bin/python3 scripts/make-test-parts.py bracket OUT.off
    /usr/bin/python3 scripts/make-test-parts.py holed-plate OUT.off [thickness]
    /usr/bin/python3 scripts/make-test-parts.py rotated-holed-plate OUT.off [thickness]
    /usr/bin/python3 scripts/make-test-parts.py rounded-box OUT.off [radius] [bands]
    /usr/bin/python3 scripts/make-test-parts.py torus|pretzel|hand OUT.off [tube_radius]  (hand: the fingers')

gear: an extruded toothed profile; each tooth is a trapezoid whose flanks meet the root circle at
a concave dihedral of about 245 degrees and the tip at a convex one of about 103 (12 teeth), far
from 90 and 180. Caps are fanned from their centre point.
rotated-box: the box [0,1] x [0,0.5] x [0,0.25] turned by 0.7 rad about (1, 2, 3).
bracket: an L-shaped angle bracket (arms 2 long, 0.6 thick, extruded 0.8) whose outer corner
is chamfered at 45 degrees (two convex edges of dihedral 135, the in-between case) and whose inner
corner is a concave edge of 270; the other edges are convex at 90.
holed-plate: a genus-3 plate, 7 x 3 cells of side 1/7 with three square through-holes (cells
(1,1), (3,1), (5,1)), 0.1 thick by default: a thin part whose every edge is convex at 90 or
concave at 270, so a polycube hex mesh of it exists and its right frame field has no singular
curve (as the box's); rotated-holed-plate: the same turned as rotated-box is.
rounded-box: the unit cube with its edges and corners rounded to radius r (0.1 by default; the
points at distance r from the cube [r, 1 - r]^3). Each face's half of a rounding is cut into
`bands` steps (8 by default): a 90-degree rounding has 2 x bands unequal facets (3.8 to 7.1
degrees for 8 bands, 8.1 to 14.0 for 4), no sharp feature, so each rounded edge forces a singular
curve along it (docs/sharp-features.md, "Where the bunny's ends come from").
torus, pretzel, hand: smooth thin parts, the zero set of an implicit function (VTK's flying
edges on a grid of 1/200 of the part's longest side, then 90 % of its triangles decimated away):
torus, a solid torus (centre-line radius 0.5, tube radius 0.12 by default); pretzel, three such
tori in a row, smoothly joined (genus 3); hand, a palm (a flattened ellipsoid) with five capsule
fingers of radius 0.07 by default. A thin tube forces singular curves along it (a loop round
its cross-section turns the aligned frames a full turn); a finger's round tip ends them, as a
ball's surface ends its eight (docs/real-parts.md, "Thin smooth parts").
Then: metricfields mesh OUT.off [--max-volume V] -o OUT.mesh
"""
import math
import sys

kind, out = sys.argv[1], sys.argv[2]


def write(verts, faces):
    with open(out, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for v in verts:
            f.write("%.17g %.17g %.17g\n" % tuple(v))
        for t in faces:
            f.write("3 %d %d %d\n" % tuple(t))
    print("wrote", out, len(verts), "vertices", len(faces), "triangles")


def rotated(points):
    """The points turned by 0.7 rad about (1, 2, 3) (Rodrigues)."""
    x, y, z = (c / math.sqrt(14) for c in (1, 2, 3))
    c, s = math.cos(0.7), math.sin(0.7)
    R = [[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
         [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
         [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]]
    return [[sum(R[r][q] * p[q] for q in range(3)) for r in range(3)] for p in points]


if kind == "rotated-box":
    size = (1.0, 0.5, 0.25)
    corners = [(i * size[0], j * size[1], k * size[2]) for k in (0, 1) for j in (0, 1) for i in (0, 1)]
    verts = rotated(corners)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    write(verts, [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))])
    sys.exit(0)


if kind == "rounded-box":
    r = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
    bands = int(sys.argv[4]) if len(sys.argv) > 4 else 8
    if not 0 < r < 0.5 or bands < 1:
        sys.exit("make-test-parts.py: rounded-box needs 0 < radius < 0.5 and bands >= 1")
    # Grid lines per axis: the flat middle in steps of about r / bands' size, the two roundings
    # in `bands` steps each; a grid point q of the cube's surface goes to c + r (q - c) / |q - c|,
    # c its nearest point of the inner cube (the identity on the flat parts).
    middle = max(1, round((1 - 2 * r) / (r / bands)))
    ticks = ([r * i / bands for i in range(bands)] + [r + (1 - 2 * r) * i / middle for i in range(middle)]
             + [1 - r + r * i / bands for i in range(bands + 1)])
    index, verts, faces = {}, [], []

    def vertex(q):
        key = tuple(round(c * 1e9) for c in q)
        if key not in index:
            c = [min(max(x, r), 1 - r) for x in q]
            d = [x - y for x, y in zip(q, c)]
            n = math.sqrt(sum(x * x for x in d))
            index[key] = len(verts)
            verts.append([y + r * x / n for x, y in zip(d, c)])
        return index[key]

    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side in (0.0, 1.0):
            for i in range(len(ticks) - 1):
                for j in range(len(ticks) - 1):
                    quad = []
                    for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                        q = [0.0, 0.0, 0.0]
                        q[axis], q[u], q[v] = side, ticks[a], ticks[b]
                        quad.append(vertex(q))
                    if side == 0.0:  # outward: (u, v, axis) is right-handed
                        quad.reverse()
                    faces += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
    write(verts, faces)
    sys.exit(0)


def implicit_part(distance, lower, upper, solid_lower, solid_upper):
    """The surface distance(x, y, z) = 0 (negative inside) over the box [lower, upper], grown to
    hold the solid's bounds [solid_lower, solid_upper] with a margin (a thicker tube than the
    default's), so that the surface is never clipped open."""
    lower = [min(l, s - 0.03) for l, s in zip(lower, solid_lower)]
    upper = [max(u, s + 0.03) for u, s in zip(upper, solid_upper)]
    import numpy as np
    import vtk
    from vtk.util import numpy_support
    step = max(u - l for l, u in zip(lower, upper)) / 200
    axes = [np.arange(l - 2 * step, u + 2 * step, step) for l, u in zip(lower, upper)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    image = vtk.vtkImageData()
    image.SetDimensions(len(axes[0]), len(axes[1]), len(axes[2]))
    image.SetOrigin(axes[0][0], axes[1][0], axes[2][0])
    image.SetSpacing(step, step, step)
    values = numpy_support.numpy_to_vtk(distance(x, y, z).ravel().astype(np.float64), deep=1)
    image.GetPointData().SetScalars(values)
    contour = vtk.vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    # Decimation keeps the surface within a small fraction of a voxel of the implicit one; the
    # tetrahedral mesher then needs far fewer triangles than flying edges writes.
    decimate = vtk.vtkQuadricDecimation()
    decimate.SetInputConnection(contour.GetOutputPort())
    decimate.SetTargetReduction(0.9)
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(decimate.GetOutputPort())
    clean.Update()
    surface = clean.GetOutput()
    verts = [surface.GetPoint(i) for i in range(surface.GetNumberOfPoints())]
    cells = surface.GetPolys()
    ids = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 3)
    # Flying edges orients the triangles towards increasing values: outward here.
    write(verts, [tuple(int(i) for i in t) for t in ids])


def smooth_union(a, b, k):
    """A union of two distance-like functions with its crease rounded over about k."""
    import numpy as np
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b * (1 - h) + a * h - k * h * (1 - h)


if kind in ("torus", "pretzel", "hand"):
    import numpy as np
    default = 0.07 if kind == "hand" else 0.12
    try:
        tube = float(sys.argv[3]) if len(sys.argv) > 3 else default
    except ValueError:
        tube = -1
    if not 0 < tube < 0.25:
        sys.exit("make-test-parts.py: %s needs 0 < tube_radius < 0.25" % kind)

    def torus(x, y, z, cx):
        return np.sqrt((np.sqrt((x - cx) ** 2 + y ** 2) - 0.5) ** 2 + z ** 2) - tube

    def capsule(x, y, z, a, b, radius):
        p, d = np.stack([x - a[0], y - a[1], z - a[2]]), np.array(b) - np.array(a)
        t = np.clip(np.tensordot(d, p, axes=1) / d.dot(d), 0.0, 1.0)
        q = p - d[:, None, None, None] * t
        return np.sqrt((q ** 2).sum(axis=0)) - radius

    if kind == "torus":
        r = 0.5 + tube
        implicit_part(lambda x, y, z: torus(x, y, z, 0.0), (-0.65, -0.65, -0.15), (0.65, 0.65, 0.15),
                      (-r, -r, -tube), (r, r, tube))
    elif kind == "pretzel":
        def pretzel(x, y, z):
            d = torus(x, y, z, -0.9)
            for cx in (0.0, 0.9):
                d = smooth_union(d, torus(x, y, z, cx), 0.05)
            return d
        r = 0.5 + tube
        implicit_part(pretzel, (-1.55, -0.65, -0.15), (1.55, 0.65, 0.15), (-0.9 - r, -r, -tube),
                      (0.9 + r, r, tube))
    else:
        def hand(x, y, z):
            d = np.sqrt((x / 0.4) ** 2 + (y / 0.45) ** 2 + (z / 0.12) ** 2) * 0.12 - 0.12
            tips = ((-0.3, 0.75), (-0.1, 0.95), (0.1, 1.0), (0.3, 0.85), (-0.55, 0.2))
            bases = ((-0.27, 0.3), (-0.09, 0.35), (0.09, 0.35), (0.27, 0.3), (-0.3, -0.05))
            for (tx, ty), (bx, by) in zip(tips, bases):
                d = smooth_union(d, capsule(x, y, z, (bx, by, 0.0), (tx, ty, 0.0), tube), 0.04)
            return d
        implicit_part(hand, (-0.7, -0.5, -0.15), (0.45, 1.1, 0.15), (-0.55 - tube, -0.45, -max(0.12, tube)),
                      (max(0.4, 0.3 + tube), 1.0 + tube, max(0.12, tube)))
    sys.exit(0)


def extrude(profile, height, centre=(0.0, 0.0)):
    """The prism over a counter-clockwise profile star-shaped about centre (caps fanned from it)."""
    n = len(profile)
    verts = [(x, y, 0.0) for x, y in profile] + [(x, y, height) for x, y in profile]
    verts += [(centre[0], centre[1], 0.0), (centre[0], centre[1], height)]
    cb, ct = 2 * n, 2 * n + 1
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces.append((i, j, n + j))
        faces.append((i, n + j, n + i))
        faces.append((cb, j, i))
        faces.append((ct, n + i, n + j))
    write(verts, faces)


if kind == "bracket":
    extrude([(0.3, 0.0), (2.0, 0.0), (2.0, 0.6), (0.6, 0.6), (0.6, 2.0), (0.0, 2.0), (0.0, 0.3)],
            0.8, centre=(0.3, 0.3))
    sys.exit(0)

if kind in ("holed-plate", "rotated-holed-plate"):
    try:
        thickness = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
    except ValueError:
        thickness = float("nan")
    if not thickness > 0:
        sys.exit("make-test-parts.py: the thickness must be a number > 0, not '%s'" % sys.argv[3])
    cell = 1.0 / 7.0
    solid = {(i, j) for i in range(7) for j in range(3)} - {(1, 1), (3, 1), (5, 1)}
    index = {}
    verts, faces = [], []

    def vertex(i, j, k):
        if (i, j, k) not in index:
            index[(i, j, k)] = len(verts)
            verts.append((i * cell, j * cell, k * thickness))
        return index[(i, j, k)]

    def quad(a, b, c, d):  # counter-clockwise seen from outside
        faces.append((a, b, c))
        faces.append((a, c, d))

    for i, j in sorted(solid):
        quad(vertex(i, j, 0), vertex(i, j + 1, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j, 0))
        quad(vertex(i, j, 1), vertex(i + 1, j, 1), vertex(i + 1, j + 1, 1), vertex(i, j + 1, 1))
        if (i - 1, j) not in solid:
            quad(vertex(i, j, 0), vertex(i, j, 1), vertex(i, j + 1, 1), vertex(i, j + 1, 0))
        if (i + 1, j) not in solid:
            quad(vertex(i + 1, j, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j + 1, 1),
                 vertex(i + 1, j, 1))
        if (i, j - 1) not in solid:
            quad(vertex(i, j, 0), vertex(i + 1, j, 0), vertex(i + 1, j, 1), vertex(i, j, 1))
        if (i, j + 1) not in solid:
            quad(vertex(i, j + 1, 0), vertex(i, j + 1, 1), vertex(i + 1, j + 1, 1),
                 vertex(i + 1, j + 1, 0))
    write(rotated(verts) if kind == "rotated-holed-plate" else verts, faces)
    sys.exit(0)

teeth = int(sys.argv[3]) if len(sys.argv) > 3 else 12
r_root = float(sys.argv[4]) if len(sys.argv) > 4 else 0.8
r_tip = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
height = float(sys.argv[6]) if len(sys.argv) > 6 else 0.4

# Per tooth period: root arc (2 segments), rising flank, tip (1 segment), falling flank.
profile = []
period = 2 * math.pi / teeth
for k in range(teeth):
    a0 = k * period
    for f, r in ((0.0, r_root), (0.2, r_root), (0.4, r_root), (0.55, r_tip), (0.85, r_tip)):
        a = a0 + f * period
        profile.append((r * math.cos(a), r * math.sin(a)))
extrude(profile, height)
