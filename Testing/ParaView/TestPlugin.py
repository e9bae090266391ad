"""The MetricFields ParaView plugin, run by pvpython and by pvbatch (Testing/ParaView/CMakeLists.txt).

1. Every proxy of the plugin's XML (one file per proxy, with the property sets of Shared.xml that
   proxies inherit through base_proxyname) is checked against the C++ class it wraps: each
   property is documented, its XML default equals the C++ default, its range / enumeration is
   accepted unchanged by the class (vtkSetClampMacro would silently move an out-of-range value),
   every Set/Get parameter of the class is exposed, filters show in the MetricFields menu, inputs
   declare their data type and array selections use the array-list widgets. Every shown property
   is in a property group; threaded filters show Use All Cores and Thread Number (the latter
   only when the former is off); no property is defined twice (shared ones are inherited).
2. The filters run in ParaView's pipeline, outputs are fetched and checked with numpy.
3. Progress: ParaView's progress handler (what the GUI progress bar listens to) observes the
   filters, and their progress events increase to 1.

Environment: METRICFIELDS_PLUGIN (the plugin .so), METRICFIELDS_PLUGIN_XML_DIR (the folder of its
server-manager XML files), METRICFIELDS_DATA_DIR; PYTHONPATH holds the metricfields package and
Testing/Python.
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from paraview.simple import *  # noqa: F401,F403

PLUGIN = os.environ["METRICFIELDS_PLUGIN"]
PLUGIN_XML_FILES = sorted(glob.glob(os.path.join(os.environ["METRICFIELDS_PLUGIN_XML_DIR"],
                                                "*.xml")))
LoadPlugin(PLUGIN, remote=False, ns=globals())

import metricfields  # noqa: E402  (from pvpython: the same library the plugin loaded)
import mf_test_util as util  # noqa: E402

VECTOR_PROPERTIES = ("IntVectorProperty", "IdTypeVectorProperty", "DoubleVectorProperty",
                     "StringVectorProperty")
ARRAY_COMMAND = "SetInputArrayToProcess"


def all_proxy_elements():
    """{(group, name): proxy element} over every XML file of the plugin."""
    proxies = {}
    for path in PLUGIN_XML_FILES:
        for group in ET.parse(path).getroot().findall("ProxyGroup"):
            for proxy in group:
                if proxy.tag.endswith("Proxy"):
                    proxies[(group.get("name"), proxy.get("name"))] = proxy
    return proxies


def flattened(proxies, element):
    """The children of a proxy after ParaView's inheritance: the base's first, then its own."""
    base = (element.get("base_proxygroup"), element.get("base_proxyname"))
    if base == (None, None):
        return list(element)
    return flattened(proxies, proxies[base]) + list(element)


def xml_proxies():
    """(group, proxy element, children with the inherited ones) for every proxy ParaView offers
    (the internal groups only hold the shared property sets)."""
    proxies = all_proxy_elements()
    for (group, _), proxy in sorted(proxies.items()):
        if not group.startswith("internal_"):
            yield group, proxy, flattened(proxies, proxy)


def documentation(element):
    doc = element.find("Documentation")
    return "" if doc is None else " ".join((doc.text or "").split())


def own_parameters(cls):
    """Names X for which the class itself (not its VTK superclass) has SetX and GetX."""
    base = cls.__mro__[1]
    names = set()
    for attr in dir(cls):
        if attr.startswith("Set") and not hasattr(base, attr) and hasattr(cls, "Get" + attr[3:]):
            names.add(attr[3:])
    return names


def as_numbers(text, kind):
    convert = float if kind == "DoubleVectorProperty" else int
    return [convert(v) for v in text.split()]


def getter_values(obj, name):
    value = getattr(obj, "Get" + name)()
    return list(value) if isinstance(value, (tuple, list)) else [value]


class TestProxyDefinitions(unittest.TestCase):
    def test_every_filter_class_has_a_proxy(self):
        # The wrapped package lists every class of the MetricFields::Filters module.
        classes = {name for name in dir(metricfields) if name.startswith("vtkMF")}
        self.assertGreaterEqual(len(classes), 6)
        wrapped = {p.get("class") for _, p, _ in xml_proxies()}
        self.assertEqual(classes - wrapped, set(), "classes without a ParaView proxy")

    def test_every_proxy_matches_its_class(self):
        exposed = {}  # class -> set of parameter names some proxy exposes
        for group, element, children in xml_proxies():
            name, class_name = element.get("name"), element.get("class")
            with self.subTest(proxy=name):
                self.assertTrue(hasattr(metricfields, class_name), class_name)
                cls = getattr(metricfields, class_name)
                self.assertTrue(documentation(element), "proxy documentation")
                proxy = sm.CreateProxy(group, name)
                self.assertIsNotNone(proxy, "ParaView cannot create %s/%s" % (group, name))
                self.check_hints(element)
                properties = exposed.setdefault(class_name, set())
                properties.update(p.get("command")[3:] for p in children
                                  if p.tag in VECTOR_PROPERTIES
                                  and p.get("command", "").startswith("Set")
                                  and p.get("command") != ARRAY_COMMAND)
                input_domains = {}
                for prop in children:
                    if prop.tag == "InputProperty":
                        self.assertIsNotNone(prop.find("DataTypeDomain"), "input data type")
                        for domain in prop.findall("InputArrayDomain"):
                            input_domains[domain.get("name")] = domain
                    if prop.tag not in VECTOR_PROPERTIES + ("InputProperty",):
                        continue
                    self.assertTrue(documentation(prop), "%s: documentation" % prop.get("name"))
                    self.assertIsNotNone(proxy.GetProperty(prop.get("name")), prop.get("name"))
                    command = prop.get("command", "")
                    if command == ARRAY_COMMAND:
                        self.check_array_selection(prop, input_domains)
                    elif prop.tag != "InputProperty" and command.startswith("Set"):
                        self.check_default_and_range(cls, prop, command[3:])
                        self.check_round_trip(proxy, prop, command[3:])
        for class_name, names in exposed.items():
            with self.subTest(cls=class_name):
                missing = own_parameters(getattr(metricfields, class_name)) - names
                self.assertFalse(missing, "parameters without a proxy property")

    def test_properties_are_grouped(self):
        # Every property the panel shows sits in one PropertyGroup, and groups name only
        # properties the proxy has.
        for _, element, children in xml_proxies():
            with self.subTest(proxy=element.get("name")):
                names = {p.get("name") for p in children if p.tag in VECTOR_PROPERTIES}
                grouped = [q.get("name") for g in children if g.tag == "PropertyGroup"
                           for q in g.findall("Property")]
                self.assertEqual(len(grouped), len(set(grouped)), "a property in two groups")
                self.assertLessEqual(set(grouped), names, "group of an unknown property")
                shown = {p.get("name") for p in children if p.tag in VECTOR_PROPERTIES
                         and p.get("panel_visibility") != "never"}
                self.assertLessEqual(shown, set(grouped), "properties outside any group")

    def test_threaded_filters_show_the_thread_properties(self):
        # The threading policy (vtkMFThreads.h): every class with UseAllCores has it as the
        # checkbox "Use All Cores" and ThreadNumber as "Thread Number", shown only when Use All
        # Cores is off.
        threaded = 0
        for group, element, children in xml_proxies():
            cls = getattr(metricfields, element.get("class"))
            if not hasattr(cls, "SetUseAllCores"):
                continue
            threaded += 1
            with self.subTest(proxy=element.get("name")):
                props = {p.get("name"): p for p in children if p.tag in VECTOR_PROPERTIES}
                use_all, number = props.get("UseAllCores"), props.get("ThreadNumber")
                self.assertIsNotNone(use_all)
                self.assertIsNotNone(number)
                self.assertEqual(use_all.get("label"), "Use All Cores")
                self.assertIsNotNone(use_all.find("BooleanDomain"))
                self.assertEqual(use_all.get("default_values"), "1")
                self.assertEqual(number.get("label"), "Thread Number")
                decorator = number.find("Hints/PropertyWidgetDecorator")
                self.assertIsNotNone(decorator, "Thread Number needs a visibility decorator")
                self.assertEqual((decorator.get("type"), decorator.get("mode"),
                                  decorator.get("property"), decorator.get("value")),
                                 ("GenericDecorator", "visibility", "UseAllCores", "0"))
                proxy = sm.CreateProxy(group, element.get("name"))
                self.assertIsNotNone(proxy.GetProperty("UseAllCores"))
        self.assertGreaterEqual(threaded, 1)

    def test_no_property_is_defined_twice(self):
        # Shared properties live once in Shared.xml and are inherited: the same definition
        # written into two proxies is a copy to keep in sync by hand.
        seen = {}
        for (group, name), element in sorted(all_proxy_elements().items()):
            for prop in element:
                if prop.tag not in VECTOR_PROPERTIES:
                    continue
                text = " ".join(ET.tostring(prop, encoding="unicode").split())
                with self.subTest(proxy=name, property=prop.get("name")):
                    self.assertNotIn(text, seen, "also defined in %s" % seen.get(text))
                seen[text] = name

    def check_hints(self, element):
        hints = element.find("Hints")
        self.assertIsNotNone(hints, "Hints")
        reader = hints.find("ReaderFactory")
        if reader is not None:
            self.assertTrue(reader.get("extensions"))
        else:
            menu = hints.find("ShowInMenu")
            self.assertIsNotNone(menu, "ShowInMenu")
            self.assertEqual(menu.get("category"), "MetricFields")

    def check_array_selection(self, prop, input_domains):
        domain = prop.find("ArrayListDomain")
        self.assertIsNotNone(domain, "array selection needs an ArrayListDomain")
        self.assertEqual(prop.get("number_of_elements"), "5")
        self.assertIn(domain.get("input_domain_name"), input_domains)

    def check_default_and_range(self, cls, prop, name):
        kind = prop.tag
        fresh = cls()
        if kind == "StringVectorProperty":
            default = prop.get("default_values")
            self.assertEqual(getter_values(fresh, name)[0], default, name)
            return
        default = as_numbers(prop.get("default_values", ""), kind)
        actual = [float(v) if kind == "DoubleVectorProperty" else int(v)
                  for v in getter_values(fresh, name)]
        self.assertEqual(default, actual, "%s: XML default vs C++ default" % name)
        values = []  # every value the XML allows at its ends must be kept as is by the class
        for domain in prop:
            if domain.tag in ("DoubleRangeDomain", "IntRangeDomain"):
                # One min / max for every element, or one per element ("0 0 0").
                low, high = [None if v is None else [float(x) for x in v.split()]
                             for v in (domain.get("min"), domain.get("max"))]
                self.assertTrue(low is not None or high is not None, "%s: empty range" % name)
                for i, d in enumerate(default):
                    if low is not None:
                        self.assertGreaterEqual(d, low[min(i, len(low) - 1)], name)
                    if high is not None:
                        self.assertLessEqual(d, high[min(i, len(high) - 1)], name)
                if len(default) == 1:
                    values += [v[0] for v in (low, high) if v is not None]
            elif domain.tag == "EnumerationDomain":
                allowed = [int(e.get("value")) for e in domain.findall("Entry")]
                self.assertTrue(set(default) <= set(allowed), name)
                values += allowed
            elif domain.tag == "BooleanDomain":
                self.assertTrue(set(default) <= {0, 1}, name)
                values += [0, 1]
        if len(default) == 1:
            for v in values:
                value = v if kind == "DoubleVectorProperty" else int(v)
                getattr(fresh, "Set" + name)(value)
                self.assertEqual(getter_values(fresh, name)[0], value,
                                 "%s: the class changes the allowed value %s" % (name, v))


    def check_round_trip(self, proxy, prop, name):
        """A non-default value set on the proxy must reach the VTK object unchanged: this goes
        through ParaView's client-server wrapping, which fails (only logging an error) when the
        XML's argument layout does not match the C++ setter."""
        kind = prop.tag
        if kind == "StringVectorProperty":
            value = ["round-trip-value"]
        else:
            default = as_numbers(prop.get("default_values", ""), kind)
            value = None
            for domain in prop:
                if domain.tag == "EnumerationDomain":
                    value = [int(domain.findall("Entry")[-1].get("value"))]
                elif domain.tag == "BooleanDomain":
                    value = [1 - default[0]]
                elif domain.tag in ("DoubleRangeDomain", "IntRangeDomain"):
                    # The range's max, or its min where the default is the max.
                    for end in ("max", "min"):
                        if domain.get(end) is not None:
                            bound = as_numbers(domain.get(end), kind)
                            value = [bound[min(i, len(bound) - 1)] for i in range(len(default))]
                            if value != default:
                                break
            if value is None or value == default:
                value = [v + 1 for v in default]  # distinct from the default in every element
        smproperty = proxy.GetProperty(prop.get("name"))
        for i, v in enumerate(value):
            smproperty.SetElement(i, v)
        proxy.UpdateVTKObjects()
        self.assertIsNotNone(proxy.GetClientSideObject(),
                             "%s: setting the value broke the server-side object" % name)
        actual = getter_values(proxy.GetClientSideObject(), name)
        if kind != "StringVectorProperty":
            actual = [float(v) for v in actual]
            value = [float(v) for v in value]
        self.assertEqual(actual, value, "%s: value set in ParaView did not reach the filter" % name)


class TestPipeline(unittest.TestCase):
    def assert_update_fails(self, proxy):
        """Updating `proxy` reports an error and produces no cells."""
        errors = []
        algorithm = proxy.GetClientSideObject()
        algorithm.AddObserver("ErrorEvent", lambda o, e: errors.append(e))
        # The executive's "returned failure" report too (keeps the log readable).
        algorithm.GetExecutive().AddObserver("ErrorEvent", lambda o, e: None)
        proxy.UpdatePipeline()
        self.assertEqual(proxy.GetDataInformation().GetNumberOfCells(), 0)
        self.assertTrue(errors)

    def fetch_tets(self, proxy):
        proxy.UpdatePipeline()
        grid = sm.Fetch(proxy)
        self.assertEqual(grid.GetClassName(), "vtkUnstructuredGrid")
        return grid, util.tets_of(grid)

    def test_tetgen_box(self):
        box = TetGenBox(Bounds=[-0.5, 1.5, 0, 1, 0, 3], MaxVolume=0.05)
        # The object ParaView drives is the wrapped class from the metricfields package.
        self.assertIsInstance(box.GetClientSideObject(), metricfields.vtkMFTetrahedralize)
        grid, (points, tets) = self.fetch_tets(box)
        np.testing.assert_array_equal(grid.GetBounds(), (-0.5, 1.5, 0, 1, 0, 3))
        volumes = util.signed_volumes(points, tets)
        self.assertTrue(np.all(volumes > 0))
        self.assertAlmostEqual(volumes.sum(), 6.0, delta=6e-12)
        self.assertLessEqual(volumes.max(), 0.05 * (1 + 1e-9))
        Delete(box)

    def test_medit_reader_and_surface_remesh(self):
        path = util.data_file("cubeS.mesh")
        vertices, tets_ref, refs = util.parse_medit(path)
        reader = OpenDataFile(path)  # the ReaderFactory hint makes .mesh ours
        self.assertEqual(reader.GetXMLName(), "MeditMeshReader")
        reader.UpdatePipeline()
        info = reader.GetDataInformation()
        self.assertEqual((info.GetNumberOfPoints(), info.GetNumberOfCells()),
                         (len(vertices), len(tets_ref)))
        ref_range = reader.CellData["MeditReference"].GetRange()
        self.assertEqual(ref_range, (refs.min(), refs.max()))
        grid, (points, tets) = self.fetch_tets(reader)
        np.testing.assert_array_equal(points, vertices)
        np.testing.assert_array_equal(tets, tets_ref)

        surface = ExtractSurface(Input=reader)
        remeshed = TetGenSurface(Input=surface, MaxVolume=0.005)
        grid, (points, tets) = self.fetch_tets(remeshed)
        volumes = util.signed_volumes(points, tets)
        self.assertTrue(np.all(volumes > 0))
        self.assertAlmostEqual(volumes.sum(), 1.0, delta=1e-12)
        np.testing.assert_array_equal(grid.GetBounds(), (0, 1, 0, 1, 0, 1))
        for proxy in (remeshed, surface, reader):
            Delete(proxy)

    def test_metric_and_connection(self):
        box = TetGenBox(MaxVolume=0.001)
        metric = MetricField(Input=box, Source="Preset", Preset="Layers 2D", K=10.0)
        metric.UpdatePipeline()
        a = metric.PointData["MetricSqrt"]
        self.assertEqual(a.GetNumberOfComponents(), 9)
        # diag(h, 1, h) with h from 1 (z = 0) to k = 10 (z = 1); no off-diagonal entries.
        ranges = [a.GetRange(c) for c in range(9)]
        self.assertEqual(ranges[0], (1.0, 10.0))
        self.assertEqual(ranges[8], (1.0, 10.0))
        self.assertEqual(ranges[4], (1.0, 1.0))
        for c in (1, 2, 3, 5, 6, 7):
            self.assertEqual(ranges[c], (0.0, 0.0))

        # With the upstream updated, the array-list domain picks the 9-component MetricSqrt.
        connection = MetricConnection(Input=metric)
        self.assertEqual(list(connection.MetricArray), ["POINTS", "MetricSqrt"])
        self.assertEqual(connection.Scheme, "Recovered")  # mf::kDefaultConnectionScheme
        connection.Scheme = "Thesis"  # the hand values below are the thesis scheme's
        self.assertEqual(connection.Scheme, "Thesis")
        grid, (points, tets) = self.fetch_tets(connection)
        self.assertEqual(grid.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0),
                         "thesis")
        middle, outer, expected_curl, expected_w = util.layered_connection_reference(points, tets)
        self.assertGreater(middle.sum(), 100)
        curl = vtk_to_numpy(grid.GetCellData().GetArray("CurlMetricSqrt")).reshape(-1, 3, 3)
        w = vtk_to_numpy(grid.GetCellData().GetArray("ConnectionW")).reshape(-1, 3, 3)
        np.testing.assert_allclose(curl[middle], expected_curl, rtol=0, atol=1e-10)
        np.testing.assert_allclose(w[middle], expected_w, rtol=0, atol=1e-10)
        np.testing.assert_allclose(w[outer], 0, rtol=0, atol=1e-10)
        self.assertEqual(connection.PointData["ConnectionWRecovered"].GetNumberOfComponents(), 9)
        # Downstream of Metric Connection two 9-component point arrays are on offer; the metric
        # selections default to MetricSqrt, not the alphabetically first ConnectionWRecovered.
        downstream = [RotationCoefficients(Input=connection, Depth=1),
                      MetricConnection(Input=connection), MetricCurvature(Input=connection),
                      AdaptiveFrameField(Input=connection, Depth=1)]
        for proxy in downstream:
            self.assertEqual(list(proxy.MetricArray)[1], "MetricSqrt", proxy.GetXMLName())
        downstream[0].UpdatePipeline()
        self.assertEqual(downstream[0].GetDataInformation().GetNumberOfPoints(), 4 ** 3)
        for proxy in reversed(downstream):
            Delete(proxy)

        # Changing an enumeration by its text re-executes with the other scheme.
        connection.Scheme = "Centroid"
        grid, _ = self.fetch_tets(connection)
        self.assertEqual(grid.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0),
                         "centroid")
        w_constant = vtk_to_numpy(grid.GetCellData().GetArray("ConnectionW")).reshape(-1, 3, 3)
        np.testing.assert_allclose(w_constant, w, rtol=0, atol=1e-12)
        for proxy in (connection, metric, box):
            Delete(proxy)

    def test_metric_design_and_curvature(self):
        box = TetGenBox(MaxVolume=0.002)
        # Constraint points from a ParaView source: one point at the box centre, size 0.25.
        centre = PointSource(Center=[0.5, 0.5, 0.5], NumberOfPoints=1, Radius=0.0)
        sized = Calculator(Input=centre, ResultArrayName="Size", Function="0.25")
        sized.UpdatePipeline()  # so that the array list of Metric Design sees Size
        design = MetricDesign(Input=box, Constraints=sized, BoundarySize=0.05)
        self.assertEqual(list(design.ConstraintArray), ["POINTS", "Size"])
        self.assertEqual(design.Mode, "Harmonic")
        grid, (points, tets) = self.fetch_tets(design)
        a = vtk_to_numpy(grid.GetPointData().GetArray("MetricSqrt")).reshape(-1, 3, 3)
        constrained = vtk_to_numpy(grid.GetPointData().GetArray("Constrained"))
        on_boundary = np.any((points == 0) | (points == 1), axis=1)
        # Every boundary vertex holds I / 0.05 exactly; the interior stays between the sizes.
        np.testing.assert_allclose(a[on_boundary], np.broadcast_to(np.eye(3) / 0.05, a[on_boundary].shape),
                                   rtol=1e-12, atol=1e-9)
        self.assertEqual(int(constrained.sum()), int(on_boundary.sum()) + 1)
        sizes = 1.0 / a[:, 0, 0]
        self.assertGreaterEqual(sizes.min(), 0.05 * (1 - 1e-12))
        self.assertLessEqual(sizes.max(), 0.25 * (1 + 1e-12))
        self.assertAlmostEqual(sizes.max(), 0.25, delta=1e-12)

        curvature = MetricCurvature(Input=design)
        self.assertEqual(list(curvature.MetricArray), ["POINTS", "MetricSqrt"])
        grid, _ = self.fetch_tets(curvature)
        values = vtk_to_numpy(grid.GetCellData().GetArray("Curvature"))
        self.assertEqual(len(values), len(tets))
        self.assertTrue(np.all(np.isfinite(values)) and values.max() > 0)
        self.assertGreater(grid.GetFieldData().GetArray("IntegratedCurvature").GetValue(0), 0)
        for proxy in (curvature, design, sized, centre, box):
            Delete(proxy)

    def constant_metric_coefficients(self, max_volume, depth):
        """TetGen box -> Metric Field (A = I) -> Rotation Coefficients at `depth`."""
        box = TetGenBox(MaxVolume=max_volume)
        metric = MetricField(Input=box, Source="Preset", Preset="Constant (A = I)")
        metric.UpdatePipeline()  # so that the array list of the next filter sees MetricSqrt
        return box, metric, RotationCoefficients(Input=metric, Depth=depth)

    def test_rotation_coefficients(self):
        # A = I: W = 0, so every transport is exactly the identity quaternion (1, 0, 0, 0).
        box, metric, coefficients = self.constant_metric_coefficients(0.01, depth=1)
        self.assertEqual(list(coefficients.MetricArray), ["POINTS", "MetricSqrt"])
        coefficients.UpdatePipeline()
        info = coefficients.GetDataInformation()
        self.assertEqual(info.GetDataClassName(), "vtkImageData")
        self.assertEqual(info.GetNumberOfPoints(), 4 ** 3)  # depth 1: 2^2 voxels per axis
        coefficients.VoxelSize = 0.125  # cubic voxels of that edge: 8 along each side of the box
        coefficients.UpdatePipeline()
        self.assertEqual(coefficients.GetDataInformation().GetNumberOfPoints(), 8 ** 3)
        coefficients.VoxelSize = 0
        coefficients.UpdatePipeline()
        self.assertEqual(coefficients.PointData["Mask"].GetRange(), (1.0, 1.0))
        for name in ("RotationXPlus", "RotationYPlus", "RotationZPlus"):
            q = coefficients.PointData[name]
            self.assertEqual(q.GetNumberOfComponents(), 4)
            np.testing.assert_allclose(q.GetRange(0), (1.0, 1.0), rtol=0, atol=1e-15)
            for c in (1, 2, 3):
                np.testing.assert_allclose(q.GetRange(c), (0.0, 0.0), rtol=0, atol=1e-15)
        for proxy in (coefficients, metric, box):
            Delete(proxy)

    def test_full_pipeline_constant_metric(self):
        # The thesis's first experiment: A = I on the unit cube gives constant boundary-aligned
        # frames, energy 0 and no singularities (MATH.md 7). Box -> metric -> coefficients ->
        # frames (with the mesh on the optional BoundaryMesh port) -> singularities.
        box, metric, coefficients = self.constant_metric_coefficients(0.005, depth=2)
        frames = FrameField(Input=coefficients, BoundaryMesh=metric, MaximumIterations=50)
        singularities = Singularities(Input=frames)
        singularities.UpdatePipeline()

        image = sm.Fetch(frames)
        self.assertEqual(image.GetDimensions(), (8, 8, 8))
        r = vtk_to_numpy(image.GetPointData().GetArray("Rotation")).reshape(-1, 3, 3)
        f = vtk_to_numpy(image.GetPointData().GetArray("Frame")).reshape(-1, 3, 3)
        np.testing.assert_allclose(f, r, rtol=0, atol=1e-12)  # F = A^-1 R with A = I
        np.testing.assert_allclose(np.sort(np.abs(r), axis=2)[:, :, :2], 0, rtol=0, atol=1e-6)
        np.testing.assert_allclose(np.linalg.det(r), 1, rtol=0, atol=1e-12)
        self.assertLess(abs(image.GetFieldData().GetArray("FinalEnergy").GetValue(0)), 1e-10)
        # Boundary voxels are constrained (2: one normal, 3: edges and corners), the rest free.
        constraint = vtk_to_numpy(image.GetPointData().GetArray("Constraint"))
        i, j, k = np.unravel_index(np.arange(512), (8, 8, 8), order="F")
        on_faces = sum(((a == 0) | (a == 7)).astype(int) for a in (i, j, k))
        np.testing.assert_array_equal(constraint, np.select([on_faces == 0, on_faces == 1],
                                                            [1, 2], 3))

        curves = sm.Fetch(singularities)
        self.assertEqual(curves.GetNumberOfCells(), 0)
        self.assertEqual(curves.GetFieldData().GetArray("NumberOfCurves").GetValue(0), 0)
        for proxy in (singularities, frames, coefficients, metric, box):
            Delete(proxy)

    def test_adaptive_frame_field(self):
        # A = I on the unit cube, leaves at the boundary to depth 3 over a depth-1 interior: the
        # three outputs (leaves as voxels, resampled image, singular graph); a constant metric
        # on a box gives constant aligned frames and no singular curve.
        box = TetGenBox(MaxVolume=0.01)
        metric = MetricField(Input=box, Source="Preset", Preset="Constant (A = I)")
        metric.UpdatePipeline()
        adaptive = AdaptiveFrameField(Input=metric, Depth=3, InteriorDepth=1, ResampleDepth=2)
        adaptive.UpdatePipeline()
        leaves = sm.Fetch(adaptive, idx=0)
        self.assertEqual(leaves.GetClassName(), "vtkUnstructuredGrid")
        depth = vtk_to_numpy(leaves.GetCellData().GetArray("Depth"))
        self.assertEqual((depth.min(), depth.max()), (1, 3))
        # The leaves tile the cube.
        sizes = 0.5 ** (depth + 1)
        self.assertAlmostEqual(float(np.sum(sizes ** 3)), 1.0, places=12)
        image = sm.Fetch(adaptive, idx=1)
        self.assertEqual(image.GetDimensions(), (8, 8, 8))
        r = vtk_to_numpy(image.GetPointData().GetArray("Rotation")).reshape(-1, 3, 3)
        np.testing.assert_allclose(np.sort(np.abs(r), axis=2)[:, :, :2], 0, rtol=0, atol=1e-6)
        curves = sm.Fetch(adaptive, idx=2)
        self.assertEqual(curves.GetFieldData().GetArray("NumberOfCurves").GetValue(0), 0)
        # A tree over MaximumMemory (MiB) is refused before it is allocated: no leaves, an error.
        adaptive.MaximumMemory = 1
        self.assert_update_fails(adaptive)
        for proxy in (adaptive, metric, box):
            Delete(proxy)

    def test_run_files_open_in_paraview(self):
        # Every file `metricfields run` writes opens with ParaView's readers; frames.vti holds
        # the frame field (Frame, Rotation and SH in float32), coefficients.vti the transports, and
        # Singularities on the two (Coefficients input) gives the run's curves.
        out = tempfile.mkdtemp(prefix="mf-pv-run-")
        try:
            subprocess.run([os.environ["METRICFIELDS_CLI"], "--quiet", "run", "--box", "0", "0",
                            "0", "1", "1", "1", "--preset", "layers2d", "--k", "10", "--depth",
                            "2", "-o", out], check=True)
            readers = {}
            for name in ("mesh.vtu", "coefficients.vti", "frames.vti", "singularities.vtp"):
                readers[name] = OpenDataFile(os.path.join(out, name))
                self.assertIsNotNone(readers[name], name)
                readers[name].UpdatePipeline()
            mesh = sm.Fetch(readers["mesh.vtu"])
            self.assertIsNotNone(mesh.GetPointData().GetArray("MetricSqrt"))
            coefficients = sm.Fetch(readers["coefficients.vti"]).GetPointData()
            frames = sm.Fetch(readers["frames.vti"]).GetPointData()
            for name in ("RotationXPlus", "RotationYPlus", "RotationZPlus", "PairValid",
                         "MetricSqrt"):
                self.assertIsNotNone(coefficients.GetArray(name), name)
                self.assertIsNone(frames.GetArray(name), name)
            for name in ("Frame", "Rotation"):
                self.assertEqual(frames.GetArray(name).GetDataTypeAsString(), "float", name)
            # SH too: the optimiser's float work vector (compact storage, the default).
            self.assertEqual(frames.GetArray("SH").GetDataTypeAsString(), "float")
            written = sm.Fetch(readers["singularities.vtp"]).GetFieldData()
            self.assertGreater(written.GetArray("NumberOfCurves").GetValue(0), 0)

            singularities = Singularities(Input=readers["frames.vti"],
                                          Coefficients=readers["coefficients.vti"])
            singularities.UpdatePipeline()
            again = sm.Fetch(singularities).GetFieldData()
            for key in ("NumberOfCurves", "Valence3Curves", "Valence5Curves", "TotalLength"):
                self.assertEqual(again.GetArray(key).GetValue(0), written.GetArray(key).GetValue(0),
                                 key)
            glyphs = FrameGlyphs(Input=readers["frames.vti"], Stride=2)
            glyphs.UpdatePipeline()
            self.assertEqual(sm.Fetch(glyphs).GetNumberOfCells(), 6 * 4 ** 3)
            for proxy in [glyphs, singularities] + list(readers.values()):
                Delete(proxy)
        finally:
            shutil.rmtree(out, ignore_errors=True)

    def frame_image(self, n=9, angle=0.3):
        """An n^3 image over [-1, 1]^3 with the constant frame F = R_z(angle) diag(1, 2, 0.5)
        as the point array Frame, served to ParaView by a trivial producer."""
        image = vtkImageData()
        image.SetDimensions(n, n, n)
        image.SetOrigin(-1, -1, -1)
        image.SetSpacing(*[2.0 / (n - 1)] * 3)
        c, s = np.cos(angle), np.sin(angle)
        frame = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.diag([1.0, 2.0, 0.5])
        array = numpy_to_vtk(np.tile(frame.ravel(), (n ** 3, 1)), deep=1)
        array.SetName("Frame")
        image.GetPointData().AddArray(array)
        producer = TrivialProducer()
        producer.GetClientSideObject().SetOutput(image)
        producer.UpdatePipeline()
        return producer, frame

    def test_frame_glyphs(self):
        producer, frame = self.frame_image()
        glyphs = FrameGlyphs(Input=producer, Stride=2, ScaleFactor=0.5)
        self.assertEqual(list(glyphs.FrameArray), ["POINTS", "Frame"])
        glyphs.UpdatePipeline()
        poly = sm.Fetch(glyphs)
        # Samples at i, j, k in {0, 2, 4, 6, 8}: 125 boxes of 6 faces and 8 corners.
        self.assertEqual(poly.GetNumberOfCells(), 6 * 125)
        self.assertEqual(poly.GetNumberOfPoints(), 8 * 125)
        self.assertEqual(glyphs.CellData["FrameAxis"].GetRange(), (0.0, 2.0))
        # Each box is centred on its sample with edges scale * F_i, scale = 0.5 * (2 * 0.25) / 2:
        # corner offsets from the centre are +-1/2 of those edges.
        corners = vtk_to_numpy(poly.GetPoints().GetData()).reshape(125, 8, 3)
        centres = corners.mean(axis=1)
        edges = 0.125 * frame
        for box in (0, 62, 124):
            offsets = corners[box] - centres[box]
            half = np.abs(np.linalg.solve(edges, offsets.T))
            np.testing.assert_allclose(half, 0.5, rtol=0, atol=1e-12)
        for proxy in (glyphs, producer):
            Delete(proxy)

    def test_frame_streamlines(self):
        producer, frame = self.frame_image()
        axis = frame[:, 0] / np.linalg.norm(frame[:, 0])
        lines = FrameStreamlines(Input=producer, Direction="Vector 0", SeedStride=4)
        self.assertEqual(list(lines.FrameArray), ["POINTS", "Frame"])
        lines.UpdatePipeline()
        poly = sm.Fetch(lines)
        # Seeds at i, j, k in {0, 4, 8}: up to 27 lines (ParaView adds no seeds of its own).
        self.assertGreater(poly.GetNumberOfCells(), 0)
        self.assertLessEqual(poly.GetNumberOfCells(), 27)
        points = vtk_to_numpy(poly.GetPoints().GetData())
        lengths = vtk_to_numpy(poly.GetCellData().GetArray("Length"))
        cells = poly.GetLines()
        offsets = vtk_to_numpy(cells.GetOffsetsArray())
        connectivity = vtk_to_numpy(cells.GetConnectivityArray())
        for c in range(poly.GetNumberOfCells()):
            x = points[connectivity[offsets[c]:offsets[c + 1]]]
            # A constant frame field gives straight lines along the chosen frame vector...
            off_line = (x - x[0]) - np.outer((x - x[0]) @ axis, axis)
            self.assertLess(np.abs(off_line).max(), 1e-12)
            # ... and Length is the polyline's length.
            self.assertAlmostEqual(lengths[c], np.linalg.norm(np.diff(x, axis=0), axis=1).sum(),
                                   delta=1e-12)

        # The optional Seeds input: one seed at the origin gives one line through it.
        seed = vtkPolyData()
        seed_points = vtkPoints()
        seed_points.InsertNextPoint(0.0, 0.0, 0.0)
        seed.SetPoints(seed_points)
        seeds = TrivialProducer()
        seeds.GetClientSideObject().SetOutput(seed)
        lines.Seeds = seeds
        lines.UpdatePipeline()
        poly = sm.Fetch(lines)
        self.assertEqual(poly.GetNumberOfCells(), 1)
        x = vtk_to_numpy(poly.GetPoints().GetData())
        np.testing.assert_allclose(x - np.outer(x @ axis, axis), 0, rtol=0, atol=1e-12)
        # It runs both ways to the image boundary x = +-1 (the axis is 0.3 rad off x).
        along = x @ axis
        self.assertGreater(along.max(), 1 / np.cos(0.3) - 0.2)
        self.assertLess(along.min(), -(1 / np.cos(0.3) - 0.2))
        for proxy in (lines, seeds, producer):
            Delete(proxy)

    def test_bad_input_fails_cleanly(self):
        reader = MeditMeshReader(FileName=util.data_file("no-such-file.mesh"))
        self.assert_update_fails(reader)
        Delete(reader)


class TestProgress(unittest.TestCase):
    def test_progress_reaches_paraview(self):
        box = TetGenBox(MaxVolume=0.0001)
        algorithm = box.GetClientSideObject()
        # ParaView's progress bar is fed by the session's vtkPVProgressHandler, which observes the
        # ProgressEvent of every algorithm it creates (the handler throttles what it forwards by
        # wall time, so its own events are not asserted here).
        self.assertTrue(algorithm.HasObserver("ProgressEvent"))
        values = []
        algorithm.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
        box.UpdatePipeline()
        # The filter's own UpdateProgress calls: increasing, with intermediate steps, complete.
        self.assertTrue(np.all(np.diff(values) >= 0), values)
        self.assertTrue(any(0 < v < 1 for v in values), values)
        self.assertEqual(values[-1], 1.0)
        Delete(box)


if __name__ == "__main__":
    result = unittest.main(argv=[sys.argv[0], "-v"], exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
