#!/usr/bin/env python3
"""The bad-input corpus: every case runs `metricfields` on a hostile input and asserts the exit
code, a substring of the message, that nothing crashed, and that the command left no file behind
(a case accepted with a warning lists the outputs it must write instead).

The inputs are generated here (small by construction: the huge-declared-size files are a few
lines). Each case runs in its own empty folder; afterwards that folder must still be empty.

    badinput.py METRICFIELDS WORKDIR [--table]     (--table: print the cases as a Markdown table)
"""
import math
import os
import shutil
import subprocess
import sys


# ---- inputs ------------------------------------------------------------------------------------
def uv_sphere(center, radius, n=12):
    """Triangles of a closed UV sphere (n rings, 2n segments), outward oriented."""
    cx, cy, cz = center

    def pts(i, j):  # exactly one point per pole and per seam position, so the surface closes
        if i in (0, n):
            return (cx, cy, cz + (radius if i == 0 else -radius))
        j %= 2 * n
        return (cx + radius * math.sin(math.pi * i / n) * math.cos(math.pi * j / n),
                cy + radius * math.sin(math.pi * i / n) * math.sin(math.pi * j / n),
                cz + radius * math.cos(math.pi * i / n))
    tris = []
    for i in range(n):
        for j in range(2 * n):
            a, b = pts(i, j), pts(i + 1, j)
            c, d = pts(i + 1, j + 1), pts(i, j + 1)
            if i != 0:
                tris.append((a, b, d))
            if i != n - 1:
                tris.append((b, c, d))
    return tris


def ascii_stl(path, tris):
    with open(path, "w") as f:
        f.write("solid s\n")
        for t in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write("   vertex %.17g %.17g %.17g\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid s\n")


XML_HEAD = '<?xml version="1.0"?>\n<VTKFile type="%s" version="1.0" byte_order="LittleEndian">\n'

ONE_TET_POINTS = ('<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'
                  "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
                  '<Cells><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3'
                  '</DataArray><DataArray type="Int64" Name="offsets" format="ascii">4</DataArray>'
                  '<DataArray type="UInt8" Name="types" format="ascii">10</DataArray></Cells>\n')


def one_tet_vtu(point_data=""):
    return (XML_HEAD % "UnstructuredGrid" + "<UnstructuredGrid>\n"
            '<Piece NumberOfPoints="4" NumberOfCells="1">\n' + point_data + ONE_TET_POINTS +
            "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")


def tets_vtu(points, tets):
    """An ASCII .vtu of linear tets."""
    return (XML_HEAD % "UnstructuredGrid" + "<UnstructuredGrid>\n"
            '<Piece NumberOfPoints="%d" NumberOfCells="%d">\n' % (len(points), len(tets)) +
            '<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">' +
            " ".join("%r %r %r" % p for p in points) + "</DataArray></Points>\n"
            '<Cells><DataArray type="Int64" Name="connectivity" format="ascii">' +
            " ".join(str(i) for t in tets for i in t) + "</DataArray>"
            '<DataArray type="Int64" Name="offsets" format="ascii">' +
            " ".join(str(4 * (i + 1)) for i in range(len(tets))) + "</DataArray>"
            '<DataArray type="UInt8" Name="types" format="ascii">' + " ".join("10" for _ in tets) +
            "</DataArray></Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")


def write_inputs(d):
    def put(name, content, mode="w"):
        with open(os.path.join(d, name), mode) as f:
            f.write(content)

    put("huge-points.vtk", "# vtk DataFile Version 3.0\nhuge\nASCII\nDATASET UNSTRUCTURED_GRID\n"
        "POINTS 1000000000000 float\n0 0 0\n")
    put("huge-points.vtu", XML_HEAD % "UnstructuredGrid" + "<UnstructuredGrid>\n"
        '<Piece NumberOfPoints="1000000000000" NumberOfCells="1">\n' + ONE_TET_POINTS +
        "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    put("huge-cells.vtu", XML_HEAD % "UnstructuredGrid" + "<UnstructuredGrid>\n"
        '<Piece NumberOfPoints="4" NumberOfCells="1000000000000">\n' + ONE_TET_POINTS +
        "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    put("huge-extent.vti", XML_HEAD % "ImageData" +
        '<ImageData WholeExtent="0 99999 0 99999 0 99999" Origin="0 0 0" Spacing="1 1 1">\n'
        '<Piece Extent="0 99999 0 99999 0 99999"><PointData><DataArray type="Float64" Name="SH" '
        'NumberOfComponents="9" format="ascii">0</DataArray></PointData></Piece>\n'
        "</ImageData>\n</VTKFile>\n")
    put("huge-vertices.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1000000000\n"
        "0 0 0 0\n")
    put("huge-triangles.stl", b"\0" * 80 + (2 ** 31).to_bytes(4, "little") + b"\0" * 50, "wb")
    put("huge-faces.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1000000000000\n"
        "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    put("truncated.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nelement face 4\n"
        "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
        "3 0 2 1\n3 0 1\n")
    garbage = bytes((i * 151 + 7) % 256 for i in range(600))  # fixed "random" bytes
    for ext in ("vtu", "vtk", "vti", "mesh", "stl", "ply", "obj", "off", "vtp"):
        put("garbage." + ext, garbage, "wb")
    for name in ("dir.vtu", "dir.mesh", "dir.stl", "dir.vti", "segments-dir"):
        os.makedirs(os.path.join(d, name), exist_ok=True)
    put("empty-segments.txt", "# no segments\n\n")
    put("string-array.vtu", one_tet_vtu(
        '<PointData><DataArray type="String" Name="Label" format="ascii">'
        "97 0 98 0 99 0 100 0</DataArray></PointData>\n"))
    put("one-tet.vtu", one_tet_vtu())
    put("one-tet-metric.vtu", one_tet_vtu(  # A = I: what coefficients and frames on a mesh need
        '<PointData><DataArray type="Float64" Name="MetricSqrt" NumberOfComponents="9" '
        'format="ascii">' + " ".join(["1 0 0 0 1 0 0 0 1"] * 4) + "</DataArray></PointData>\n"))
    tet = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    put("two-components.vtu", tets_vtu(tet + [(x + 3, y, z) for x, y, z in tet],
                                       [(0, 1, 2, 3), (4, 5, 6, 7)]))
    put("unused-point.vtu", tets_vtu(tet + [(5.0, 5.0, 5.0)], [(0, 1, 2, 3)]))
    put("non-manifold.vtu", tets_vtu(tet + [(0.2, 0.2, -1.0), (0.2, 0.2, -2.0)],
                                     [(0, 1, 2, 3), (0, 1, 2, 4), (0, 1, 2, 5)]))
    put("folded.vtu", tets_vtu(tet + [(0.2, 0.2, 0.5)], [(0, 1, 2, 3), (0, 1, 2, 4)]))
    ascii_stl(os.path.join(d, "two-spheres.stl"),
              uv_sphere((0, 0, 0), 0.5) + uv_sphere((0.3, 0, 0), 0.5))
    ascii_stl(os.path.join(d, "open-sphere.stl"), uv_sphere((0, 0, 0), 0.5)[3:])


# ---- cases -------------------------------------------------------------------------------------
# (name, arguments, exit code, message substring). Paths starting with "@" are inputs.
RUN_BOX = ["run", "--box", "0", "0", "0", "1", "1", "1", "--preset", "constant"]
MATRIX = ["--matrix"] + ["1", "0", "0", "0", "1", "0", "0", "0", "1"]
CASES = [
    # declared sizes (SIGABRT inside VTK's readers before)
    ("legacy-1e12-points", ["metric", "@huge-points.vtk", "--preset", "constant", "-o", "o.vtu"],
     1, "declares POINTS 1000000000000"),
    ("vtu-1e12-points", ["metric", "@huge-points.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, 'declares NumberOfPoints="1000000000000"'),
    ("vtu-1e12-cells", ["coefficients", "@huge-cells.vtu", "-o", "o.vti"],
     1, 'declares NumberOfCells="1000000000000"'),
    ("vti-extent-frames", ["frames", "@huge-extent.vti", "-o", "o.vti"],
     1, "declares the extent 0 99999 0 99999 0 99999"),
    ("vti-extent-singularities", ["singularities", "@huge-extent.vti", "-o", "o.vtp"],
     1, "declares the extent 0 99999 0 99999 0 99999"),
    ("vti-extent-export", ["export", "@huge-extent.vti", "@one-tet.vtu", "-o", "o.fra"],
     1, "declares the extent 0 99999 0 99999 0 99999"),
    ("export-garbage-image", ["export", "@garbage.vti", "@huge-points.vtu", "-o", "o.fra"],
     1, "is not a VTK XML file"),
    ("vtu-1e12-frames-mesh", ["frames", "@huge-points.vtu", "--depth", "1", "-o", "o.vti"],
     1, 'declares NumberOfPoints="1000000000000"'),
    ("vtu-1e12-walk", ["walk", "@huge-points.vtu", "--segments", "@empty-segments.txt",
                       "-o", "o.txt"], 1, 'declares NumberOfPoints="1000000000000"'),
    ("medit-1e9-vertices", ["metric", "@huge-vertices.mesh", "--preset", "constant",
                            "-o", "o.vtu"], 1, "section Vertices declares 1000000000 elements"),
    ("stl-2e9-triangles", ["mesh", "@huge-triangles.stl", "-o", "o.vtu"],
     1, "declares 2147483648 triangles (binary STL)"),
    ("ply-1e12-faces", ["mesh", "@huge-faces.ply", "-o", "o.vtu"],
     1, "declares element face 1000000000000"),
    ("ply-truncated", ["mesh", "@truncated.ply", "-o", "o.vtu"],
     1, "item 1 of element face 4 has too few values"),
    # directories and garbage
    ("dir-as-mesh", ["metric", "@dir.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, "is a directory, not a file"),
    ("dir-as-medit", ["metric", "@dir.mesh", "--preset", "constant", "-o", "o.vtu"],
     1, "is a directory, not a file"),
    ("dir-as-surface", ["mesh", "@dir.stl", "-o", "o.vtu"], 1, "is a directory, not a file"),
    ("dir-as-image", ["singularities", "@dir.vti", "-o", "o.vtp"], 1, "is a directory, not a file"),
    ("dir-as-segments", ["walk", "@one-tet.vtu", "--segments", "@segments-dir", "-o", "o.txt"],
     1, "is a directory, not a file"),
    ("no-segments", ["walk", "@one-tet.vtu", "--segments", "@empty-segments.txt", "-o", "o.txt"],
     1, "holds no segments"),
    ("garbage-vtu", ["metric", "@garbage.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, "is not a VTK XML file (it starts with '\\x07"),
    ("garbage-vtk", ["metric", "@garbage.vtk", "--preset", "constant", "-o", "o.vtu"],
     1, "is not a legacy VTK file"),
    ("garbage-vti", ["frames", "@garbage.vti", "-o", "o.vti"], 1, "is not a VTK XML file"),
    ("garbage-mesh", ["metric", "@garbage.mesh", "--preset", "constant", "-o", "o.vtu"],
     1, "holds binary data, but .mesh is a text format"),
    ("garbage-stl", ["mesh", "@garbage.stl", "-o", "o.vtu"], 1, "triangles (binary STL)"),
    ("garbage-ply", ["mesh", "@garbage.ply", "-o", "o.vtu"], 1, "is not a PLY file"),
    ("garbage-obj", ["mesh", "@garbage.obj", "-o", "o.vtu"],
     1, "holds binary data, but .obj is a text format"),
    ("garbage-off", ["mesh", "@garbage.off", "-o", "o.vtu"],
     1, "holds binary data, but .off is a text format"),
    ("garbage-vtp", ["mesh", "@garbage.vtp", "-o", "o.vtu"], 1, "is not a VTK XML file"),
    ("missing-mesh", ["metric", "@nonexistent.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, "cannot open"),
    # surfaces and boxes TetGen crashed on (segfault) or meshed into nothing
    ("self-intersecting-surface", ["mesh", "@two-spheres.stl", "-o", "o.vtu"],
     1, "the surface intersects itself: "),
    ("self-intersecting-run", ["run", "@two-spheres.stl", "--preset", "constant", "--depth", "1",
                               "-o", "out"], 1, "the surface intersects itself: "),
    ("open-surface", ["mesh", "@open-sphere.stl", "-o", "o.vtu"],
     1, "the surface is not closed: 5 boundary edges"),
    ("tiny-box", ["mesh", "--box", "0", "0", "0", "1e-100", "1e-100", "1e-100", "-o", "o.vtu"],
     2, "--box: axis 0 has [0, 1e-100]; sides and coordinates must lie within [1e-30, 1e30]"),
    ("tiny-box-run", ["run", "--box", "0", "0", "0", "1e-100", "1e-100", "1e-100", "--preset",
                      "constant", "--depth", "1", "-o", "out"], 2, "within [1e-30, 1e30]"),
    ("nan-box", ["mesh", "--box", "0", "0", "0", "nan", "1", "1", "-o", "o.vtu"],
     2, "axis 0 has [0, nan], not finite"),
    ("thin-box", ["mesh", "--box", "0", "0", "0", "1", "1", "1e-9", "-o", "o.vtu"],
     2, "below 1e-6 of the longest"),
    # option values: a usage error (exit 2) that names the problem
    ("matrix-1e300", ["metric", "@one-tet.vtu", "--matrix", "1e300", "0", "0", "0", "1", "0", "0",
                      "0", "1", "-o", "o.vtu"], 2, "is numerically singular"),
    ("matrix-1e-300", ["metric", "@one-tet.vtu", "--matrix", "1e-300", "0", "0", "0", "1", "0",
                       "0", "0", "1", "-o", "o.vtu"], 2, "eigenvalues range from 1e-300 to 1"),
    ("matrix-scale-1e100", ["metric", "@one-tet.vtu", "--matrix", "1e100", "0", "0", "0", "1e100",
                            "0", "0", "0", "1e100", "-o", "o.vtu"], 2, "outside [1e-30, 1e+30]"),
    ("k-1e300", ["metric", "@one-tet.vtu", "--preset", "layers2d", "--k", "1e300", "-o", "o.vtu"],
     2, "--k: metric preset layers2d: parameter k = 1.0000000000000001e+300 must be a finite "
        "positive number within [1e-30, 1e30]"),
    ("matrix-8-numbers", ["metric", "@one-tet.vtu", "--matrix", "1", "0", "0", "0", "1", "0", "0",
                          "0", "-o", "o.vtu"], 2, "option --matrix needs 9 values, got 8"),
    ("box-5-numbers", ["mesh", "--box", "0", "0", "0", "1", "1", "-o", "o.vtu"],
     2, "option --box needs 6 values, got 5"),
    ("tau-mult-1e300", ["frames", "@one-tet.vtu", "--tau-mult", "1e300", "-o", "o.vti"],
     2, "--tau-mult must be in (0, 1e12], got 1e+300"),
    ("eps-0-transport", ["transport", "@one-tet.vtu", "--segments", "@empty-segments.txt",
                         "--eps", "0", "-o", "o.txt"], 2, "--eps must be finite and > 0"),
    ("eps-0-coefficients", ["coefficients", "@one-tet.vtu", "--eps", "0", "-o", "o.vti"],
     2, "--eps must be finite and > 0"),
    # the voxel grid: --depth, --voxel-size, --stretched, --bounds, --max-memory (a value that is
    # bad whatever the mesh is a usage error; one too coarse or too fine for this mesh is exit 1)
    *[("voxel-size-" + name, RUN_BOX + ["--voxel-size", value, "--dry-run"],
       2, "--voxel-size must be finite and > 0, got " + value)
      for name, value in (("0", "0"), ("negative", "-0.1"), ("nan", "nan"), ("inf", "inf"))],
    ("voxel-size-1e309", RUN_BOX + ["--voxel-size", "1e309", "--dry-run"],
     2, "option --voxel-size expects a number, got '1e309'"),
    ("voxel-size-1e300", RUN_BOX + ["--voxel-size", "1e300", "--dry-run"],
     1, "the voxel size 1e+300 (VoxelSize, --voxel-size) is larger than half the longest side of "
        "the box, 0.5"),
    ("voxel-size-1e-300", RUN_BOX + ["--voxel-size", "1e-300", "--dry-run"],
     1, "voxel size 1e-300 needs 1e+300 voxels along axis 0, more than 1048576"),
    ("voxel-size-tiny-dry-run", RUN_BOX + ["--voxel-size", "1e-3", "--dry-run"],
     1, "the grid 1024 x 1024 x 1024 = 1073741824 voxels has more than the 16777216 voxels the "
        "coefficients accept"),
    ("voxel-size-tiny-run", RUN_BOX + ["--voxel-size", "1e-3", "-o", "out"],
     1, "has more than the 16777216 voxels the coefficients accept"),
    ("depth-8-dry-run", RUN_BOX + ["--depth", "8", "--dry-run"],
     1, "the grid 512 x 512 x 512 = 134217728 voxels has more than the 16777216"),
    ("voxel-size-and-stretched", RUN_BOX + ["--voxel-size", "0.1", "--stretched", "--dry-run"],
     2, "--voxel-size gives cubic voxels of that size: it does not go with --depth or --stretched"),
    ("voxel-size-and-depth", RUN_BOX + ["--voxel-size", "0.1", "--depth", "3", "--dry-run"],
     2, "it does not go with --depth or --stretched"),
    ("stretched-without-depth", RUN_BOX + ["--stretched", "--dry-run"],
     2, "--depth D is required"),
    ("depth-11", RUN_BOX + ["--depth", "11", "--dry-run"], 2, "--depth must be between 0 and 10"),
    ("depth-negative", RUN_BOX + ["--depth", "-1", "--stretched", "--dry-run"],
     2, "--depth must be between 0 and 10"),
    ("depth-fraction", RUN_BOX + ["--depth", "3.5", "--dry-run"],
     2, "option --depth expects an integer, got '3.5'"),
    ("boundary-voxels-unknown", RUN_BOX + ["--depth", "2", "--boundary-voxels", "diagonal",
                                            "--dry-run"],
     2, "--boundary-voxels: boundary voxels: 'diagonal' is neither 'crossing' nor 'neighbour'"),
    ("max-normal-blend-91", RUN_BOX + ["--depth", "2", "--max-normal-blend", "91", "--dry-run"],
     2, "--max-normal-blend must be in [0, 90] degrees, got 91"),
    ("feature-angle-90", RUN_BOX + ["--depth", "2", "--feature-angle", "90", "--dry-run"],
     2, "--feature-angle must be in [1, 89] degrees, got 90"),
    ("max-memory-nan", RUN_BOX + ["--depth", "2", "--max-memory", "nan", "--dry-run"],
     2, "--max-memory must be in [0, 1e12] (MiB; 0 = 3/4 of the physical memory), got nan"),
    ("max-memory-1e300", RUN_BOX + ["--depth", "2", "--max-memory", "1e300", "--dry-run"],
     2, "--max-memory must be in [0, 1e12]"),
    *[("feature-angle-" + value, RUN_BOX + ["--depth", "1", "--feature-angle", value, "--dry-run"],
       2, "--feature-angle must be in [1, 89] degrees, got " + value)
      for value in ("nan", "0.5", "90", "inf")],
    ("frames-feature-angle-nan", ["frames", "@one-tet-metric.vtu", "--feature-angle", "nan", "-o",
                                  "o.vti"], 2, "--feature-angle must be in [1, 89] degrees"),
    ("coefficients-voxel-size-1e300", ["coefficients", "@one-tet-metric.vtu", "--voxel-size",
                                       "1e300", "-o", "o.vti"],
     1, "is larger than half the longest side of the box, 0.5"),
    ("coefficients-voxel-size-1e-4", ["coefficients", "@one-tet-metric.vtu", "--voxel-size",
                                      "1e-4", "-o", "o.vti"],
     1, "The grid 10240 x 10240 x 10240 has 1.07374e+12 voxels, more than MaximumNumberOfVoxels"),
    ("coefficients-voxel-size-and-dimensions", ["coefficients", "@one-tet-metric.vtu",
                                                "--voxel-size", "0.1", "--dimensions", "2", "2",
                                                "2", "-o", "o.vti"],
     2, "--dimensions gives the voxel counts: it does not go with --voxel-size or --stretched"),
    ("coefficients-stretched-and-dimensions", ["coefficients", "@one-tet-metric.vtu",
                                               "--stretched", "--dimensions", "2", "2", "2", "-o",
                                               "o.vti"], 2, "it does not go with --voxel-size"),
    ("bounds-1e-200", ["coefficients", "@one-tet-metric.vtu", "--bounds", "0", "0", "0", "1e-200",
                       "1e-200", "1e-200", "-o", "o.vti"],
     2, "--bounds: the voxel box [0, 1e-200] x [0, 1e-200] x [0, 1e-200] is out of range"),
    ("bounds-inverted", ["coefficients", "@one-tet-metric.vtu", "--bounds", "1", "0", "0", "0", "1",
                         "1", "-o", "o.vti"],
     2, "--bounds: axis 0 has [1, 0]; every axis needs min < max"),
    ("bounds-nan", ["coefficients", "@one-tet-metric.vtu", "--bounds", "0", "0", "0", "1", "nan",
                    "1", "-o", "o.vti"], 2, "--bounds: axis 1 has [0, nan]"),
    ("frames-voxel-size-1e300", ["frames", "@one-tet-metric.vtu", "--voxel-size", "1e300", "-o",
                                 "o.vti"], 1, "is larger than half the longest side of the box"),
    ("frames-voxel-size-tiny", ["frames", "@one-tet-metric.vtu", "--voxel-size", "1e-4", "-o",
                                "o.vti"], 1, "refused before allocating"),
    ("frames-image-voxel-size", ["frames", "@huge-extent.vti", "--voxel-size", "0.1", "-o",
                                 "o.vti"], 2, "--voxel-size and --stretched apply to a mesh input"),
    # data problems: exit 1, the reason on the first line
    ("frames-mesh-without-metric", ["frames", "@one-tet.vtu", "--depth", "1", "-o", "o.vti"],
     1, "error: rotation coefficients failed: missing point array 'MetricSqrt'"),
    ("string-metric-array", ["metric", "@string-array.vtu", "--from-array", "Label", "-o",
                             "o.vtu"], 1, "point array 'Label' for the metric is not numeric"),
    ("run-missing-input", ["run", "@nonexistent.vtu", "--preset", "constant", "--depth", "1",
                           "-o", "out"], 1, "cannot open"),
    # mesh quality: refused, or accepted with a warning (then the output is written)
    ("non-manifold-mesh", ["metric", "@non-manifold.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, "is shared by 3 cells (0, 1, 2): the mesh is not a manifold"),
    ("folded-mesh", ["metric", "@folded.vtu", "--preset", "constant", "-o", "o.vtu"],
     1, "cells 0 and 1 overlap: both lie on the same side of their shared face"),
    ("two-components", ["metric", "@two-components.vtu", "--preset", "constant", "-o", "o.vtu"],
     0, "warning: Metric: the mesh has 2 connected components", ["o.vtu"]),
    ("unused-point", ["metric", "@unused-point.vtu", "--preset", "constant", "-o", "o.vtu"],
     0, "warning: Metric: 1 points are used by no tet (the first is point 4)", ["o.vtu"]),
]


def run_case(program, inputs, work, case):
    name, arguments, code, message = case[:4]
    written = case[4] if len(case) > 4 else []  # outputs of a case accepted with a warning
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    args = [os.path.join(inputs, a[1:]) if a.startswith("@") else a for a in arguments]
    proc = subprocess.run([program] + args, cwd=folder, capture_output=True, timeout=120)
    err = proc.stderr.decode("utf-8", "replace")
    problems = []
    if proc.returncode != code:
        problems.append("exit code %d, expected %d" % (proc.returncode, code))
    if message not in err:
        problems.append("stderr lacks %r" % message)
    if any(b < 32 and b not in (9, 10, 13) or b > 126 for b in proc.stderr):
        problems.append("stderr holds raw binary bytes")
    left = sorted(os.listdir(folder))
    if left != sorted(written):
        problems.append("left %s behind, expected %s" % (left or "nothing", written or "nothing"))
    first = err.strip().splitlines()[0] if err.strip() else ""
    first = first.replace(inputs + "/", "")
    return problems, first, err


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    program, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    inputs = os.path.join(work, "inputs")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(inputs)
    write_inputs(inputs)
    failures = 0
    rows = []
    for case in CASES:
        problems, first, err = run_case(program, inputs, work, case)
        rows.append((case, first))
        if problems:
            failures += 1
            print("FAIL %s: %s\n  stderr: %s" % (case[0], "; ".join(problems), err.strip()))
        else:
            print("ok   %s" % case[0])
    if "--table" in sys.argv:
        print("\n| case | command | exit | message (first line) |\n|---|---|---|---|")
        for (name, arguments, code, *_), first in rows:
            print("| %s | `%s` | %d | %s |" % (name, " ".join(a.lstrip("@") for a in arguments),
                                               code, first.replace("|", "\\|")))
    print("%d of %d cases failed" % (failures, len(CASES)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
