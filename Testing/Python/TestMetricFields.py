"""The metricfields Python package with ParaView's vtkmodules: filters chain like any VTK class, and
their outputs are checked with numpy against references computed here (mf_test_util)."""
import os
import re
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCleanPolyData
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mf_test_util as util  # noqa: E402

import metricfields  # noqa: E402


class ErrorCatcher:
    """Collects the vtkErrorMacro messages of one algorithm and of its executive (which reports
    the failed request); observing them also keeps them off stderr."""

    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, self.on_error)

    # VTK passes the message as call data only to callables that declare its type.
    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        self.messages.append(message)


class ProgressRecorder:
    def __init__(self, algorithm):
        self.values = []
        self.algorithm = algorithm
        algorithm.AddObserver(vtkCommand.ProgressEvent, self)

    def __call__(self, caller, event):
        self.values.append(self.algorithm.GetProgress())


class TestPackage(unittest.TestCase):
    def test_import_exposes_filters(self):
        # Every class of the module's `classes` list (Filters/CMakeLists.txt) must be wrapped.
        cmake = open(os.path.join(util.DATA_DIR, "..", "..", "Filters", "CMakeLists.txt")).read()
        listed = re.search(r"set\(classes\s+([^)]*)\)", cmake).group(1).split()
        self.assertIn("vtkMFMeditReader", listed)
        for name in listed:
            self.assertTrue(hasattr(metricfields, name), name)
            self.assertTrue(getattr(metricfields, name)().IsA("vtkAlgorithm"), name)
        self.assertRegex(metricfields.__version__, r"^\d+\.\d+\.\d+$")


class TestTetrahedralize(unittest.TestCase):
    def mesh_box(self, bounds, max_volume):
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetBounds(*bounds)
        mesher.SetMaxVolume(max_volume)
        progress = ProgressRecorder(mesher)
        mesher.Update()
        return mesher.GetOutput(), progress.values

    def test_box_volume_and_orientation(self):
        bounds = (-0.5, 1.5, 0.0, 1.0, 0.0, 3.0)  # volume 2 * 1 * 3 = 6
        grid, progress = self.mesh_box(bounds, 0.05)
        self.assertEqual(grid.GetPoints().GetDataType(), VTK_DOUBLE)
        np.testing.assert_array_equal(grid.GetBounds(), bounds)
        points, tets = util.tets_of(grid)
        volumes = util.signed_volumes(points, tets)
        # TetGen "a" bounds every tet, so at least 6 / 0.05 = 120 of them.
        self.assertGreaterEqual(len(tets), 120)
        self.assertTrue(np.all(volumes > 0), "tets must be positively oriented")
        self.assertLessEqual(volumes.max(), 0.05 * (1 + 1e-9))
        self.assertAlmostEqual(volumes.sum(), 6.0, delta=6.0 * 1e-12)
        # Every point is used and lies in the box.
        self.assertEqual(np.unique(tets).size, len(points))
        # Progress goes to ParaView's progress bar through these events: increasing, ending at 1.
        self.assertGreaterEqual(len(progress), 2)
        self.assertTrue(np.all(np.diff(progress) >= 0), progress)
        self.assertEqual(progress[-1], 1.0)

    def test_finer_bound_gives_more_tets(self):
        coarse, _ = self.mesh_box((0, 1, 0, 1, 0, 1), 0.01)
        fine, _ = self.mesh_box((0, 1, 0, 1, 0, 1), 0.001)
        self.assertGreater(fine.GetNumberOfCells(), 5 * coarse.GetNumberOfCells())

    def test_flat_box_is_an_error(self):
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetBounds(0, 1, 0, 1, 1, 1)
        errors = ErrorCatcher(mesher)
        mesher.Update()
        self.assertEqual(mesher.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("axis 2 has [1, 1]" in m for m in errors.messages), errors.messages)

    def surface_error(self, surface):
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetInputData(surface)
        errors = ErrorCatcher(mesher)
        mesher.Update()
        self.assertEqual(mesher.GetOutput().GetNumberOfCells(), 0)
        return " ".join(errors.messages)

    def test_self_intersecting_surface_is_an_error(self):
        # Two spheres whose centres are 0.3 apart: TetGen segfaulted (the interpreter died).
        append = vtkAppendPolyData()
        for x in (0.0, 0.3):
            sphere = vtkSphereSource()
            sphere.SetCenter(x, 0, 0)
            append.AddInputConnection(sphere.GetOutputPort())
        clean = vtkCleanPolyData()
        clean.SetInputConnection(append.GetOutputPort())
        clean.Update()
        message = self.surface_error(clean.GetOutput())
        self.assertRegex(message, r"the surface intersects itself: \d+ pairs of faces meet")
        # One sphere alone is closed and meshes.
        sphere = vtkSphereSource()
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetInputConnection(sphere.GetOutputPort())
        mesher.Update()
        self.assertGreater(mesher.GetOutput().GetNumberOfCells(), 0)

    def test_open_surface_is_an_error(self):
        half = vtkSphereSource()
        half.SetEndTheta(180)  # a half sphere, open along its cut
        half.Update()
        message = self.surface_error(half.GetOutput())
        self.assertRegex(message, r"the surface is not closed: \d+ boundary edges")

    def test_tiny_box_is_an_error(self):
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetBounds(0, 1e-100, 0, 1e-100, 0, 1e-100)
        errors = ErrorCatcher(mesher)
        mesher.Update()
        self.assertEqual(mesher.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("within [1e-30, 1e30]" in m for m in errors.messages), errors.messages)

    def test_low_radius_edge_ratio_is_an_error(self):
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetRadiusEdgeRatio(1.05)
        errors = ErrorCatcher(mesher)
        mesher.Update()
        self.assertEqual(mesher.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("below 1.1" in m for m in errors.messages), errors.messages)


class TestMeditReader(unittest.TestCase):
    def read(self, name):
        reader = metricfields.vtkMFMeditReader()
        reader.SetFileName(util.data_file(name))
        reader.Update()
        return reader

    def test_matches_independent_parser(self):
        vertices, tets, refs = util.parse_medit(util.data_file("cubeS.mesh"))
        self.assertEqual((len(vertices), len(tets)), (843, 2974))  # Testing/Data/README.md
        grid = self.read("cubeS.mesh").GetOutput()
        points, cells = util.tets_of(grid)
        self.assertEqual(grid.GetPoints().GetDataType(), VTK_DOUBLE)
        np.testing.assert_array_equal(points, vertices)
        np.testing.assert_array_equal(cells, tets)
        np.testing.assert_array_equal(
            vtk_to_numpy(grid.GetCellData().GetArray("MeditReference")), refs)

    def test_cube_volume(self):
        # The file keeps its own orientation, so sum |volume|; cubeS is the unit cube.
        grid = self.read("cubeS.mesh").GetOutput()
        points, tets = util.tets_of(grid)
        volumes = util.signed_volumes(points, tets)
        self.assertTrue(np.all(volumes != 0))
        self.assertAlmostEqual(np.abs(volumes).sum(), 1.0, delta=1e-12)
        np.testing.assert_array_equal(grid.GetBounds(), (0, 1, 0, 1, 0, 1))

    def test_missing_file_is_an_error(self):
        reader = metricfields.vtkMFMeditReader()
        reader.SetFileName(util.data_file("no-such-file.mesh"))
        errors = ErrorCatcher(reader)
        reader.Update()
        self.assertEqual(reader.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("no-such-file.mesh" in m for m in errors.messages), errors.messages)


def box_mesh(bounds=(0, 1, 0, 1, 0, 1), max_volume=0.001):
    mesher = metricfields.vtkMFTetrahedralize()
    mesher.SetBounds(*bounds)
    mesher.SetMaxVolume(max_volume)
    return mesher


def layers2d_box_metric(max_volume, k=10.0):
    """The unit cube's TetGen mesh with the Layers 2D metric: (mesher, metric), the mesher returned
    too because an output port does not keep its producer alive."""
    mesher = box_mesh(max_volume=max_volume)
    metric = metricfields.vtkMFMetricField()
    metric.SetInputConnection(mesher.GetOutputPort())
    metric.SetPreset(metricfields.vtkMFMetricField.PRESET_LAYERS_2D)
    metric.SetK(k)
    return mesher, metric


def layer_profile(k, t):
    """h_k(t) of the layered presets (MATH.md section 7), written out independently."""
    return np.where(t <= 1 / 3, 1.0, np.where(t >= 2 / 3, k, 3 * t * (k - 1) - k + 2))


def point_matrices(grid, name):
    return vtk_to_numpy(grid.GetPointData().GetArray(name)).reshape(-1, 3, 3)


def cell_matrices(grid, name):
    return vtk_to_numpy(grid.GetCellData().GetArray(name)).reshape(-1, 3, 3)


class TestMetricField(unittest.TestCase):
    def run_metric(self, upstream, **settings):
        metric = metricfields.vtkMFMetricField()
        if isinstance(upstream, vtkUnstructuredGrid):
            metric.SetInputData(upstream)
        else:
            metric.SetInputConnection(upstream.GetOutputPort())
        for key, value in settings.items():
            getattr(metric, "Set" + key)(*value if isinstance(value, tuple) else (value,))
        errors = ErrorCatcher(metric)
        metric.Update()
        return metric.GetOutput(), errors.messages

    def test_layers2d_preset_on_a_stretched_box(self):
        # Coordinates are normalised to the box, so the layers follow t = z / 3 here.
        k = 10.0
        grid, errors = self.run_metric(box_mesh((0, 2, 0, 1, 0, 3), 0.01),
                                       Preset=metricfields.vtkMFMetricField.PRESET_LAYERS_2D, K=k)
        self.assertEqual(errors, [])
        a = point_matrices(grid, "MetricSqrt")
        z = vtk_to_numpy(grid.GetPoints().GetData())[:, 2]
        h = layer_profile(k, z / 3.0)
        expected = np.zeros_like(a)
        expected[:, 0, 0] = expected[:, 2, 2] = h
        expected[:, 1, 1] = 1.0
        np.testing.assert_allclose(a, expected, rtol=0, atol=1e-13)
        # Both constant layers and the ramp are sampled.
        self.assertEqual(a[:, 0, 0].min(), 1.0)
        self.assertEqual(a[:, 0, 0].max(), k)
        self.assertTrue(np.any((h > 1) & (h < k)))

    def test_radial_preset(self):
        k = 4.0
        grid, errors = self.run_metric(box_mesh(max_volume=0.005),
                                       Preset=metricfields.vtkMFMetricField.PRESET_RADIAL, K=k)
        self.assertEqual(errors, [])
        a = point_matrices(grid, "MetricSqrt")
        x = vtk_to_numpy(grid.GetPoints().GetData())
        r = np.abs(x - 0.5).max(axis=1)
        s = np.clip((r - 1 / 6) * 6, 0, 1)  # 0 in the inner third, 1 in the outer third
        np.testing.assert_allclose(a, (1 + (k - 1) * s)[:, None, None] * np.eye(3),
                                   rtol=0, atol=1e-13)

    def test_constant_metric_is_square_rooted(self):
        # g = Q diag(1, 4, 9) Q^T must give A = Q diag(1, 2, 3) Q^T.
        q, _ = np.linalg.qr(np.array([[1.0, 2, 0], [0, 1, 3], [1, 0, 1]]))
        g = q @ np.diag([1.0, 4, 9]) @ q.T
        grid, errors = self.run_metric(box_mesh(max_volume=0.05),
                                       Source=metricfields.vtkMFMetricField.CONSTANT,
                                       ConstantMatrix=(tuple(g.ravel()),), IsMetric=True)
        self.assertEqual(errors, [])
        a = point_matrices(grid, "MetricSqrt")
        np.testing.assert_allclose(a, np.broadcast_to(q @ np.diag([1.0, 2, 3]) @ q.T, a.shape),
                                   rtol=0, atol=1e-13)

    def test_array_and_size_field_sources(self):
        mesher = box_mesh(max_volume=0.01)
        mesher.Update()
        grid = vtkUnstructuredGrid()
        grid.DeepCopy(mesher.GetOutput())
        x = vtk_to_numpy(grid.GetPoints().GetData())
        # A 6-component metric g in VTK tensor order (XX, YY, ZZ, XY, YZ, XZ), varying per point.
        g6 = np.column_stack([4 + x[:, 0], 1 + x[:, 1], 9 + x[:, 2], 0.5 * x[:, 2],
                              np.zeros(len(x)), 0.25 * np.ones(len(x))])
        g_array = numpy_to_vtk(g6, deep=1)
        g_array.SetName("g")
        grid.GetPointData().AddArray(g_array)
        h_array = numpy_to_vtk(0.5 + x[:, 0], deep=1)
        h_array.SetName("h")
        grid.GetPointData().AddArray(h_array)

        out, errors = self.run_metric(grid, Source=metricfields.vtkMFMetricField.ARRAY,
                                      IsMetric=True,
                                      InputArrayToProcess=(0, 0, 0,
                                                           vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                                           "g"))
        self.assertEqual(errors, [])
        a = point_matrices(out, "MetricSqrt")
        g = np.zeros((len(x), 3, 3))
        for c, (i, j) in enumerate([(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)]):
            g[:, i, j] = g[:, j, i] = g6[:, c]
        np.testing.assert_allclose(a @ a, g, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a, np.transpose(a, (0, 2, 1)), rtol=0, atol=1e-14)
        self.assertTrue(np.all(np.linalg.eigvalsh(a) > 0))

        out, errors = self.run_metric(grid, Source=metricfields.vtkMFMetricField.SIZE_FIELD,
                                      InputArrayToProcess=(0, 0, 0,
                                                           vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                                           "h"))
        self.assertEqual(errors, [])
        np.testing.assert_allclose(point_matrices(out, "MetricSqrt"),
                                   np.eye(3)[None] / (0.5 + x[:, 0])[:, None, None],
                                   rtol=1e-15, atol=0)

    def test_non_spd_matrix_is_an_error(self):
        grid, errors = self.run_metric(box_mesh(max_volume=0.05),
                                       Source=metricfields.vtkMFMetricField.CONSTANT,
                                       ConstantMatrix=((1, 0, 0, 0, -1, 0, 0, 0, 1),))
        self.assertEqual(grid.GetNumberOfPoints(), 0)
        self.assertTrue(any("positive definite" in m for m in errors), errors)


class TestConnection(unittest.TestCase):
    def layered_connection(self, scheme):
        mesher, metric = layers2d_box_metric(0.001)
        connection = metricfields.vtkMFConnection()
        connection.SetInputConnection(metric.GetOutputPort())
        connection.SetScheme(scheme)
        connection.Update()
        return connection.GetOutput()

    def test_layered_metric_closed_form(self):
        grid = self.layered_connection(metricfields.vtkMFConnection.THESIS)
        self.assertEqual(grid.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0),
                         "thesis")
        points, tets = util.tets_of(grid)
        middle, outer, expected_curl, expected_w = util.layered_connection_reference(points, tets)
        self.assertGreater(middle.sum(), 100)
        self.assertGreater(outer.sum(), 100)
        curl = cell_matrices(grid, "CurlMetricSqrt")
        w = cell_matrices(grid, "ConnectionW")
        np.testing.assert_allclose(curl[middle], expected_curl, rtol=0, atol=1e-10)
        np.testing.assert_allclose(w[middle], expected_w, rtol=0, atol=1e-10)
        np.testing.assert_allclose(curl[outer], 0, rtol=0, atol=1e-10)
        np.testing.assert_allclose(w[outer], 0, rtol=0, atol=1e-10)
        # The vertex-recovered W averages the curls of the tets around a vertex: where all of them
        # lie in the middle layer it is the closed form at the vertex.
        wv = point_matrices(grid, "ConnectionWRecovered")
        inner = np.setdiff1d(np.unique(tets[middle]), np.unique(tets[~middle]))
        self.assertGreater(len(inner), 10)
        expected_wv = np.zeros((len(inner), 3, 3))
        expected_wv[:, 0, 1] = -27.0 / (27.0 * points[inner, 2] - 8.0)
        np.testing.assert_allclose(wv[inner], expected_wv, rtol=0, atol=1e-10)

    def test_constant_metric_scheme_agrees_at_centroids(self):
        thesis = cell_matrices(self.layered_connection(metricfields.vtkMFConnection.THESIS),
                               "ConnectionW")
        constant = self.layered_connection(metricfields.vtkMFConnection.CONSTANT_METRIC)
        self.assertEqual(
            constant.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0), "centroid")
        np.testing.assert_allclose(cell_matrices(constant, "ConnectionW"), thesis,
                                   rtol=0, atol=1e-12)

    def test_missing_metric_is_an_error(self):
        mesher = box_mesh(max_volume=0.05)  # a port does not keep its producer alive
        connection = metricfields.vtkMFConnection()
        connection.SetInputConnection(mesher.GetOutputPort())
        errors = ErrorCatcher(connection)
        connection.Update()
        self.assertEqual(connection.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("MetricSqrt" in m for m in errors.messages), errors.messages)


def quaternion_matrices(q):
    """Rotation matrices of unit quaternions (w, x, y, z), shape (n, 4) -> (n, 3, 3)."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], 1)


class TestRotationCoefficients(unittest.TestCase):
    def test_cubic_voxels_on_a_non_cubic_box(self):
        # The unit lattice scaled to 1 x 0.5 x 0.25: at depth 5 the voxels are cubic, 64 x 32 x 16
        # of them (StretchedVoxels: the 64^3 of before); VoxelSize sets the edge directly.
        grid = util.lattice_grid(2)
        points = grid.GetPoints()
        for i in range(points.GetNumberOfPoints()):
            x, y, z = points.GetPoint(i)
            points.SetPoint(i, x, 0.5 * y, 0.25 * z)
        metric = metricfields.vtkMFMetricField()
        metric.SetInputData(grid)
        metric.SetPreset(metricfields.vtkMFMetricField.PRESET_CONSTANT)
        coefficients = metricfields.vtkMFRotationCoefficients()
        coefficients.SetInputConnection(metric.GetOutputPort())
        coefficients.SetDepth(5)
        coefficients.Update()
        image = coefficients.GetOutput()
        self.assertEqual(image.GetDimensions(), (64, 32, 16))
        self.assertEqual(image.GetSpacing(), (1 / 64,) * 3)
        coefficients.StretchedVoxelsOn()
        coefficients.Update()
        self.assertEqual(coefficients.GetOutput().GetDimensions(), (64, 64, 64))
        coefficients.StretchedVoxelsOff()
        coefficients.SetVoxelSize(0.125)
        coefficients.Update()
        self.assertEqual(coefficients.GetOutput().GetDimensions(), (8, 4, 2))

    def test_layered_metric_transport_closed_form(self):
        # Layers 2D (k = 10) on a 6^3 Kuhn lattice: the layer planes z = 1/3, 2/3 are lattice
        # planes, so between them the linear A = diag(h, 1, h), h = 27 z - 8, is exact and W = 0
        # except W[0][1] = -27 / h (MATH.md 2). W does not vary along x, so the transport to the
        # +x neighbour is exactly the rotation about +y by -27 / h(z) * dx; along y and z, and
        # in the constant layers, the transport is the identity (MATH.md 7: rotations about y).
        metric = metricfields.vtkMFMetricField()
        metric.SetInputData(util.lattice_grid(6))
        metric.SetPreset(metricfields.vtkMFMetricField.PRESET_LAYERS_2D)
        metric.SetK(10.0)
        coefficients = metricfields.vtkMFRotationCoefficients()
        coefficients.SetInputConnection(metric.GetOutputPort())
        coefficients.SetDepth(2)  # 8^3 voxels, centres at (i + 1/2) / 8
        coefficients.SetSchemeToThesis()  # the exact linear A above is the thesis scheme's W
        coefficients.Update()
        image = coefficients.GetOutput()
        self.assertEqual(image.GetDimensions(), (8, 8, 8))
        np.testing.assert_allclose(image.GetOrigin(), [1 / 16] * 3, rtol=0, atol=1e-15)
        np.testing.assert_allclose(image.GetSpacing(), [1 / 8] * 3, rtol=0, atol=1e-15)
        data = image.GetPointData()
        mask = vtk_to_numpy(data.GetArray("Mask"))
        valid = vtk_to_numpy(data.GetArray("PairValid")).astype(bool)
        self.assertTrue(np.all(mask == 1))  # every centre lies in the (convex) cube
        # Voxel (i, j, k) is point i + 8 (j + 8 k); only the last voxel of a row has no +x pair.
        i, j, k = np.unravel_index(np.arange(512), (8, 8, 8), order="F")
        np.testing.assert_array_equal(valid[:, 0], i < 7)
        np.testing.assert_array_equal(valid[:, 1], j < 7)
        np.testing.assert_array_equal(valid[:, 2], k < 7)

        identity = np.broadcast_to(np.eye(3), (512, 3, 3))
        for name in ("RotationYPlus", "RotationZPlus"):
            q = vtk_to_numpy(data.GetArray(name))
            np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, rtol=0, atol=1e-14)
            np.testing.assert_allclose(quaternion_matrices(q), identity, rtol=0, atol=1e-12)
        rx = quaternion_matrices(vtk_to_numpy(data.GetArray("RotationXPlus")))
        z = (k + 0.5) / 8
        middle = (z > 1 / 3) & (z < 2 / 3) & valid[:, 0]
        outer = ((z < 1 / 3) | (z > 2 / 3)) & valid[:, 0]
        self.assertEqual(middle.sum(), 2 * 7 * 8)  # z = 7/16 and 9/16
        angle = -27.0 / (27.0 * z[middle] - 8.0) / 8.0
        c, s_ = np.cos(angle), np.sin(angle)
        expected = np.zeros((middle.sum(), 3, 3))
        expected[:, 0, 0] = expected[:, 2, 2] = c
        expected[:, 0, 2], expected[:, 2, 0], expected[:, 1, 1] = s_, -s_, 1.0
        np.testing.assert_allclose(rx[middle], expected, rtol=0, atol=1e-12)
        np.testing.assert_allclose(rx[outer], identity[outer], rtol=0, atol=1e-12)


class TestFramePipeline(unittest.TestCase):
    def test_constant_metric_box_has_aligned_frames_and_no_singularities(self):
        # A = I on the unit cube: the optimal boundary-aligned field is constant and axis-aligned
        # (MATH.md 7: energy 0, no singularities). F = A^-1 R = R here.
        mesher = box_mesh(max_volume=0.005)
        metric = metricfields.vtkMFMetricField()
        metric.SetInputConnection(mesher.GetOutputPort())
        metric.SetPreset(metricfields.vtkMFMetricField.PRESET_CONSTANT)
        coefficients = metricfields.vtkMFRotationCoefficients()
        coefficients.SetInputConnection(metric.GetOutputPort())
        coefficients.SetDepth(2)
        frames = metricfields.vtkMFFrameField()
        frames.SetInputConnection(coefficients.GetOutputPort())
        frames.SetMaximumIterations(50)
        singularities = metricfields.vtkMFSingularities()
        singularities.SetInputConnection(frames.GetOutputPort())
        progress = ProgressRecorder(frames)
        # Double precision to round-off; the default (compact storage: float arrays) to float's.
        self.assertTrue(frames.GetSinglePrecision())
        for single, tol in ((False, 1e-12), (True, 1e-6)):
            frames.SetSinglePrecision(single)
            singularities.Update()
            self.assertEqual(progress.values[-1], 1.0)

            image = frames.GetOutput()
            self.assertEqual(image.GetPointData().GetArray("Rotation").GetDataTypeAsString(),
                             "float" if single else "double")
            f = vtk_to_numpy(image.GetPointData().GetArray("Frame")).reshape(-1, 3, 3)
            r = vtk_to_numpy(image.GetPointData().GetArray("Rotation")).reshape(-1, 3, 3)
            r = r.astype(np.float64)
            self.assertEqual(len(f), 512)
            np.testing.assert_allclose(f, r, rtol=0, atol=tol)
            np.testing.assert_allclose(r @ np.transpose(r, (0, 2, 1)),
                                       np.broadcast_to(np.eye(3), r.shape), rtol=0, atol=tol)
            np.testing.assert_allclose(np.linalg.det(r), 1, rtol=0, atol=tol)
            # Axis-aligned: every column is +-e_i, i.e. |R| is a permutation matrix.
            np.testing.assert_allclose(np.sort(np.abs(r), axis=2)[:, :, :2], 0, rtol=0, atol=1e-6)
            final = image.GetFieldData().GetArray("FinalEnergy").GetValue(0)
            self.assertLess(abs(final), 1e-10)

        curves = singularities.GetOutput()
        self.assertEqual(curves.GetNumberOfCells(), 0)
        self.assertEqual(curves.GetFieldData().GetArray("NumberOfCurves").GetValue(0), 0)
        self.assertEqual(curves.GetFieldData().GetArray("LoopsTested").GetValue(0),
                         3 * 7 * 7 * 8)  # interior edges of the 8^3 centre lattice

    def test_adaptive_constant_metric_box(self):
        # The octree pipeline on the same problem: boundary leaves at depth 3 over a depth-1
        # interior tile the cube, every leaf's frame is axis-aligned, energy 0, no curves.
        mesher = box_mesh(max_volume=0.005)
        metric = metricfields.vtkMFMetricField()
        metric.SetInputConnection(mesher.GetOutputPort())
        metric.SetPreset(metricfields.vtkMFMetricField.PRESET_CONSTANT)
        adaptive = metricfields.vtkMFAdaptiveFrameField()
        adaptive.SetInputConnection(metric.GetOutputPort())
        adaptive.SetDepth(3)
        adaptive.SetInteriorDepth(1)
        progress = ProgressRecorder(adaptive)
        adaptive.Update()
        self.assertEqual(progress.values[-1], 1.0)
        leaves = adaptive.GetOutput()
        depth = vtk_to_numpy(leaves.GetCellData().GetArray("Depth"))
        self.assertAlmostEqual(float(np.sum(0.5 ** (3 * (depth + 1)))), 1.0, places=12)
        r = vtk_to_numpy(leaves.GetCellData().GetArray("Rotation")).reshape(-1, 3, 3)
        np.testing.assert_allclose(np.sort(np.abs(r), axis=2)[:, :, :2], 0, rtol=0, atol=1e-6)
        self.assertLess(abs(leaves.GetFieldData().GetArray("FinalEnergy").GetValue(0)), 1e-10)
        image = adaptive.GetResampledOutput()
        self.assertEqual(image.GetDimensions(), (16, 16, 16))
        curves = adaptive.GetSingularGraphOutput()
        self.assertEqual(curves.GetFieldData().GetArray("NumberOfCurves").GetValue(0), 0)

    def test_per_tet_field_with_one_singular_line(self):
        # One frame per tet (the cell array Frame, as a .fra holds it) turning by azimuth / 4
        # about z around the line x = 0.53, y = 0.46: one valence-3 curve from z = 0 to z = 1.
        grid = util.lattice_grid(6)
        centres = np.array([np.mean([grid.GetPoint(grid.GetCell(t).GetPointId(v))
                                     for v in range(4)], axis=0)
                            for t in range(grid.GetNumberOfCells())])
        a = np.arctan2(centres[:, 1] - 0.46, centres[:, 0] - 0.53) / 4
        frames = np.zeros((len(a), 3, 3))
        frames[:, 0, 0] = frames[:, 1, 1] = np.cos(a)
        frames[:, 1, 0], frames[:, 0, 1], frames[:, 2, 2] = np.sin(a), -np.sin(a), 1
        array = numpy_to_vtk(frames.reshape(-1, 9), deep=True)
        array.SetName("Frame")
        grid.GetCellData().AddArray(array)
        singularities = metricfields.vtkMFSingularities()
        singularities.SetInputData(grid)
        singularities.Update()
        fd = singularities.GetOutput().GetFieldData()
        self.assertEqual(fd.GetArray("NumberOfCurves").GetValue(0), 1)
        self.assertEqual(fd.GetArray("Valence3Curves").GetValue(0), 1)
        self.assertEqual(fd.GetArray("BoundaryEnds").GetValue(0), 2)
        self.assertAlmostEqual(fd.GetArray("TotalLength").GetValue(0), 1.0, delta=0.05)

    def test_singularities_take_the_transports_from_the_coefficients_port(self):
        # Frames without the coefficient arrays (PassCoefficientArrays off) and the coefficients
        # on the second port give the curves of frames that carry them (layers2d: curved).
        mesher, metric = layers2d_box_metric(0.002)
        coefficients = metricfields.vtkMFRotationCoefficients()
        coefficients.SetInputConnection(metric.GetOutputPort())
        coefficients.SetDepth(2)
        curves = {}
        for passed in (True, False):
            frames = metricfields.vtkMFFrameField()
            frames.SetInputConnection(coefficients.GetOutputPort())
            frames.SetBoundaryMeshConnection(metric.GetOutputPort())
            frames.SetPassCoefficientArrays(passed)
            singularities = metricfields.vtkMFSingularities()
            singularities.SetInputConnection(frames.GetOutputPort())
            if not passed:
                singularities.SetCoefficientsConnection(coefficients.GetOutputPort())
            singularities.Update()
            data = frames.GetOutput().GetPointData()
            for name in ("RotationXPlus", "PairValid", "MetricSqrt"):
                self.assertEqual(data.GetArray(name) is not None, passed, name)
            fd = singularities.GetOutput().GetFieldData()
            curves[passed] = [fd.GetArray(n).GetValue(0) for n in
                              ("NumberOfCurves", "Valence3Curves", "Valence5Curves",
                               "TotalLength", "MaxResidualAngle")]
        self.assertGreater(curves[True][0], 0)
        self.assertEqual(curves[False], curves[True])


class TestChaining(unittest.TestCase):
    def test_surface_of_medit_cube_remeshed_by_tetgen(self):
        # Medit reader -> VTK's surface filter -> TetGen on that surface: the enclosed volume
        # (the unit cube) is preserved, and the remeshed tets are positively oriented.
        reader = metricfields.vtkMFMeditReader()
        reader.SetFileName(util.data_file("cubeS.mesh"))
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(reader.GetOutputPort())
        mesher = metricfields.vtkMFTetrahedralize()
        mesher.SetInputConnection(surface.GetOutputPort())
        mesher.SetMaxVolume(0.005)
        mesher.Update()
        surface_triangles = surface.GetOutput().GetNumberOfCells()
        self.assertGreater(surface_triangles, 12)
        grid = mesher.GetOutput()
        points, tets = util.tets_of(grid)
        volumes = util.signed_volumes(points, tets)
        self.assertTrue(np.all(volumes > 0))
        self.assertAlmostEqual(volumes.sum(), 1.0, delta=1e-12)
        self.assertLessEqual(volumes.max(), 0.005 * (1 + 1e-9))
        np.testing.assert_array_equal(grid.GetBounds(), (0, 1, 0, 1, 0, 1))


if __name__ == "__main__":
    unittest.main()
