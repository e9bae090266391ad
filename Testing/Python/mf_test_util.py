"""Helpers shared by the Python and ParaView tests: independent references computed with numpy.

Nothing here calls MetricFields code, so the tests compare the filters against an implementation
they do not share (a Medit parser written from the format description, tet volumes from the
determinant formula).
"""
import os

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import VTK_TETRA

DATA_DIR = os.environ.get(
    "METRICFIELDS_DATA_DIR",
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data"))


def data_file(name):
    return os.path.join(DATA_DIR, name)


def parse_medit(path):
    """Vertices (n, 3), 0-based tets (m, 4) and tet references (m,) of an ASCII Medit file."""
    with open(path) as f:
        tokens = f.read().split()
    vertices = tets = refs = None
    i = 0
    while i < len(tokens):
        word = tokens[i]
        if word == "Vertices":
            n = int(tokens[i + 1])
            block = np.array(tokens[i + 2:i + 2 + 4 * n], dtype=float).reshape(n, 4)
            vertices = block[:, :3]
            i += 2 + 4 * n
        elif word == "Tetrahedra":
            m = int(tokens[i + 1])
            block = np.array(tokens[i + 2:i + 2 + 5 * m], dtype=np.int64).reshape(m, 5)
            tets, refs = block[:, :4] - 1, block[:, 4]
            i += 2 + 5 * m
        else:
            i += 1
    return vertices, tets, refs


def tets_of(grid):
    """Points (n, 3) and tets (m, 4) of a vtkUnstructuredGrid made only of VTK_TETRA cells."""
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if not np.all(types == VTK_TETRA):
        raise AssertionError("grid has non-tetra cells: %s" % np.unique(types))
    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    if not np.array_equal(offsets, 4 * np.arange(len(offsets))):
        raise AssertionError("cell offsets are not those of 4-point cells")
    tets = vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    return points, tets


def signed_volumes(points, tets):
    """det(p1 - p0, p2 - p0, p3 - p0) / 6: positive for VTK's positive tet orientation."""
    p = points[tets]
    return np.linalg.det(np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]],
                                  axis=1)) / 6.0


def layered_connection_reference(points, tets):
    """Closed form of the connection of the Layers 2D preset with k = 10 on the unit cube.

    A = diag(h, 1, h), h = 27 z - 8 in the middle layer 1/3 <= z <= 2/3. Tets with all four
    vertices in that layer see this linear A exactly, so curl A has the single entry (y, column 0)
    = h' = 27 and W = 0 except W[0][1] = -h'/h(centroid) (MATH.md section 2). Tets in the constant
    layers (all vertices at z <= 1/3 or all at z >= 2/3) have curl 0 and W = 0.
    Returns (middle mask, outer mask, expected curl of the middle tets, expected W of them).
    """
    z = points[tets][:, :, 2]
    lo, hi, zc = z.min(axis=1), z.max(axis=1), z.mean(axis=1)
    middle = (lo >= 1 / 3) & (hi <= 2 / 3)
    outer = (hi <= 1 / 3) | (lo >= 2 / 3)
    curl = np.zeros((middle.sum(), 3, 3))
    curl[:, 1, 0] = 27.0
    w = np.zeros((middle.sum(), 3, 3))
    w[:, 0, 1] = -27.0 / (27.0 * zc[middle] - 8.0)
    return middle, outer, curl, w


def lattice_grid(n):
    """vtkUnstructuredGrid of the unit cube: an n^3 lattice of cubes, each split into the 6 Kuhn
    tets (x0, x0 + e_a, x0 + e_a + e_b, x0 + 1) over the axis orders (a, b, c). Every lattice
    plane is a union of tet faces, so a metric that is linear between two planes is exact there.
    """
    from itertools import permutations

    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid

    ijk = np.stack(np.meshgrid(*[np.arange(n + 1)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    index = lambda c: c[..., 0] * (n + 1) ** 2 + c[..., 1] * (n + 1) + c[..., 2]  # noqa: E731
    cubes = np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    tets = []
    for order in permutations(range(3)):
        corners = [np.zeros(3, dtype=np.int64)]
        for axis in order:
            step = corners[-1].copy()
            step[axis] += 1
            corners.append(step)
        tets.append(np.stack([index(cubes + c) for c in corners], axis=1))
    tets = np.concatenate(tets).astype(np.int64)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(ijk.astype(float) / n, deep=1))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(4 * np.arange(len(tets) + 1), deep=1),
                  numpy_to_vtkIdTypeArray(tets.ravel(), deep=1))
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.SetCells(VTK_TETRA, cells)
    return grid
