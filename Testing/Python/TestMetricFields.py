"""The metricfields Python package with ParaView's vtkmodules: filters chain like any VTK class, and
their outputs are checked with numpy against references computed here (mf_test_util)."""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_STRING, vtkCommand
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter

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
        # Every class of Filters/CMakeLists.txt's `classes` list must be wrapped; these exist now.
        for name in ("vtkMFMeditReader", "vtkMFTetrahedralize"):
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
