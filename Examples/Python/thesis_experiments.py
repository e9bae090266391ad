"""The experiments of the thesis "3D Metric Fields" (MATH.md section 7) with the metricfields
Python package: the same pipeline, files and pictures as the C++ example mfExampleThesis.

    PYTHONPATH=build/lib/python3.11/site-packages xvfb-run -a /usr/bin/python3 \
        Examples/Python/thesis_experiments.py --experiment layers2d --k 10 --depth 4 --out results
    ... --experiment constant --mesh Testing/Data/octopus-low.mesh --depth 4 --out results

Pipeline: vtkMFTetrahedralize (the unit cube) or vtkMFMeditReader (--mesh) -> vtkMFMetricField
(the preset) -> vtkMFRotationCoefficients (Depth) -> vtkMFFrameField (boundary normals from the
mesh) -> vtkMFSingularities. Writes <out>/<name>-mesh.vtu, -frames.vti, -singularities.vtp and
the pictures -metric.png, -glyphs.png, -streamlines.png, -singularities.png (offscreen; needs an
X display, hence xvfb-run), prints one summary line, then checks the outputs with numpy and exits
with status 1 if a check fails (so the script doubles as a smoke test).

/usr/bin/python3 on purpose: it sees Debian's ParaView vtkmodules, which the package is built
against (a python3 from a venv or pyenv does not).
"""
import argparse
import os
import sys
import time

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkLookupTable, vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersCore import vtkCutter, vtkTubeFilter
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLImageDataWriter,
                                 vtkXMLPolyDataReader, vtkXMLPolyDataWriter,
                                 vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter)
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations of the above)

from thesis_common import field, needs_x_display, summary, x_display_opens

try:
    import metricfields
except ImportError as error:
    sys.exit("cannot import metricfields (%s): set PYTHONPATH=<build>/lib/python3.11/site-packages "
             "and use /usr/bin/python3" % error)

SCHEMES = {
    "thesis": metricfields.vtkMFRotationCoefficients.THESIS,
    "recovered": metricfields.vtkMFRotationCoefficients.RECOVERED,
    "centroid": metricfields.vtkMFRotationCoefficients.CENTROID,
    "piecewise-constant": metricfields.vtkMFRotationCoefficients.PIECEWISE_CONSTANT,
    "constant": metricfields.vtkMFRotationCoefficients.CENTROID,  # the old name of centroid
    "regge": metricfields.vtkMFRotationCoefficients.PIECEWISE_CONSTANT,
}

DEFAULT_SCHEME = "recovered"  # what mfExampleThesis uses

# piecewise-constant: each tet's metric from the point values (docs/discretisation.md)
CELL_METRICS = {
    "mean": metricfields.vtkMFRotationCoefficients.CELL_METRIC_MEAN,
    "edge-lengths": metricfields.vtkMFRotationCoefficients.CELL_METRIC_EDGE_LENGTHS,
}

PRESETS = {
    "constant": metricfields.vtkMFMetricField.PRESET_CONSTANT,
    "layers2d": metricfields.vtkMFMetricField.PRESET_LAYERS_2D,
    "layers-iso": metricfields.vtkMFMetricField.PRESET_LAYERS_ISOTROPIC,
    "radial": metricfields.vtkMFMetricField.PRESET_RADIAL,
}


class PipelineErrors:
    """Collects the vtkErrorMacro messages of the pipeline's algorithms, so that a failed run ends
    with a short message and an exit status instead of empty files. (Their executives' follow-up
    "returned failure for request" reports, with a dump of the request, add nothing and are
    left out; a stage that fails silently still shows as "no output".)"""

    def __init__(self):
        self.messages = []

    def watch(self, *algorithms):
        for algorithm in algorithms:
            algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
            # Observing the executive's report keeps it (and its request dump) off stderr.
            algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda *_: None)

    # VTK passes the message as call data only to callables that declare its type.
    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        # "ERROR: In file, line N\nclass (address): text": keep the class and the text.
        text = message.strip().split("): ", 1)[-1]
        self.messages.append("%s: %s" % (caller.GetClassName(), text))


def experiment_name(args):
    # The C++ example's naming, so that both write the same files for the same run.
    name = args.experiment
    if args.experiment != "constant":
        name += "-k%d" % int(args.k)
    if args.mesh:
        name += "-" + os.path.splitext(os.path.basename(args.mesh))[0]
    return name + "-d%d" % args.depth


def build_pipeline(args):
    if not args.mesh:
        source = metricfields.vtkMFTetrahedralize()  # the unit cube
        source.SetMaxVolume(args.max_volume)
    elif args.mesh.endswith(".vtu"):
        source = vtkXMLUnstructuredGridReader()
        source.SetFileName(args.mesh)
    else:
        source = metricfields.vtkMFMeditReader()
        source.SetFileName(args.mesh)
    # A = g^(1/2) at the mesh vertices.
    metric = metricfields.vtkMFMetricField()
    metric.SetInputConnection(source.GetOutputPort())
    metric.SetSourceToPreset()
    metric.SetPreset(PRESETS[args.experiment])
    metric.SetK(args.k)
    # Parallel transport between neighbouring voxel centres.
    coefficients = metricfields.vtkMFRotationCoefficients()
    coefficients.SetInputConnection(metric.GetOutputPort())
    coefficients.SetDepth(args.depth)
    coefficients.SetScheme(SCHEMES[args.scheme])
    coefficients.SetCellMetric(CELL_METRICS[args.cell_metric])
    # The frame field; the mesh's boundary faces give the boundary normals (not the staircase of
    # the voxel mask, which would be wrong on the octopus).
    frames = metricfields.vtkMFFrameField()
    frames.SetInputConnection(coefficients.GetOutputPort())
    frames.SetBoundaryMeshConnection(metric.GetOutputPort())
    frames.SetMaximumIterations(args.steps)
    singularities = metricfields.vtkMFSingularities()
    singularities.SetInputConnection(frames.GetOutputPort())
    return source, metric, coefficients, frames, singularities


def write(writer_class, data, path):
    writer = writer_class()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.SetDataModeToBinary()  # appended data does not read back with Debian 12's expat
    if not writer.Write():
        raise SystemExit("cannot write %s" % path)


def points_of(data, name, components=None):
    array = vtk_to_numpy(data.GetPointData().GetArray(name))
    return array.reshape(-1, *components) if components else array


# --- Scenes: the same as Examples/Cxx/mfScenes.cxx (fixed camera and colours). ---

def add_outline(renderer, data):
    outline = vtkOutlineFilter()
    outline.SetInputData(data)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(outline.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.2, 0.2, 0.2)
    actor.GetProperty().SetLineWidth(2.0)
    renderer.AddActor(actor)


def add_metric_slice(renderer, mesh, axis, component):
    """The plane through the mesh's centre with normal `axis`, coloured by one component of
    MetricSqrt (0..8, row-major)."""
    b = mesh.GetBounds()
    plane = vtkPlane()
    plane.SetOrigin(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]))
    normal = [0.0, 0.0, 0.0]
    normal[axis] = 1.0
    plane.SetNormal(normal)
    cutter = vtkCutter()
    cutter.SetInputData(mesh)
    cutter.SetCutFunction(plane)
    cutter.Update()
    low, high = cutter.GetOutput().GetPointData().GetArray("MetricSqrt").GetRange(component)
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)
    lut.SetVectorModeToComponent()
    lut.SetVectorComponent(component)
    lut.SetTableRange(low, high if high > low else low + 1.0)  # A = I: a one-colour slice
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(cutter.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("MetricSqrt")
    mapper.SetLookupTable(lut)
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    add_outline(renderer, mesh)


def add_frame_glyphs(renderer, frames, stride):
    glyphs = metricfields.vtkMFFrameGlyphs()
    glyphs.SetInputData(frames)
    glyphs.SetStride(stride)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(3)
    for axis, rgb in enumerate([(0.85, 0.25, 0.2), (0.3, 0.7, 0.3), (0.25, 0.4, 0.85)]):
        lut.SetTableValue(axis, *rgb, 1.0)
    lut.SetTableRange(0, 2)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(glyphs.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("FrameAxis")
    mapper.SetColorModeToMapScalars()  # FrameAxis is unsigned char: not to be taken as colours
    mapper.SetLookupTable(lut)
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    add_outline(renderer, frames)
    return glyphs


def add_streamlines(renderer, frames, direction, seed_stride):
    lines = metricfields.vtkMFFrameStreamlines()
    lines.SetInputData(frames)
    lines.SetDirection(direction)
    lines.SetSeedStride(seed_stride)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(lines.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.1, 0.3, 0.6)
    actor.GetProperty().SetLineWidth(1.5)
    renderer.AddActor(actor)
    add_outline(renderer, frames)


def valence_lookup_table():
    """Valence 3 red, 4 (unused) grey, 5 blue, everything else (Valence 0: other types) yellow."""
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(7)
    for v in range(7):
        lut.SetTableValue(v, 0.95, 0.8, 0.1, 1.0)
    lut.SetTableValue(3, 0.85, 0.15, 0.15, 1.0)
    lut.SetTableValue(4, 0.6, 0.6, 0.6, 1.0)
    lut.SetTableValue(5, 0.15, 0.3, 0.85, 1.0)
    lut.SetTableRange(0, 6)
    lut.Build()
    return lut


def add_singularity_tubes(renderer, curves, radius):
    tubes = vtkTubeFilter()
    tubes.SetInputData(curves)
    tubes.SetRadius(radius)
    tubes.SetNumberOfSides(12)
    tubes.CappingOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(tubes.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("Valence")
    mapper.SetLookupTable(valence_lookup_table())
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)


def render_png(renderer, path, size=(800, 640)):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    focal = np.array(camera.GetFocalPoint())
    direction = np.array([1.0, -1.6, 0.9])
    camera.SetPosition(*(focal + camera.GetDistance() * direction / np.linalg.norm(direction)))
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Zoom(1.05)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    window.Finalize()
    return grab.GetOutput()


# --- Checks with numpy: invariants every run must satisfy, and the thesis's closed forms. ---

def layer_profile(k, t):
    """h_k(t) (MATH.md section 7): 1 for t <= 1/3, k for t >= 2/3, 3t(k-1) - k + 2 between."""
    return np.where(t <= 1 / 3, 1.0, np.where(t >= 2 / 3, k, 3 * t * (k - 1) - k + 2))


def preset_metric(experiment, k, points, bounds):
    """A = g^(1/2) of a preset at `points`, written out from MATH.md 7 independently of the
    filter (coordinates normalised to the mesh's bounding box)."""
    low, high = np.array(bounds[0::2]), np.array(bounds[1::2])
    u = (points - low) / (high - low)
    a = np.zeros((len(points), 3, 3))
    if experiment == "constant":
        a[:] = np.eye(3)
    elif experiment == "layers2d":
        h = layer_profile(k, u[:, 2])
        a[:, 0, 0], a[:, 1, 1], a[:, 2, 2] = h, 1.0, h
    elif experiment == "layers-iso":
        a[:] = layer_profile(k, u[:, 2])[:, None, None] * np.eye(3)
    else:
        # Radial: 1 for r < 1/6, k for r > 1/3, linear between (r: infinity-norm distance to
        # the centre) -- the layer profile at t = 2r.
        r = np.abs(u - 0.5).max(axis=1)
        a[:] = layer_profile(k, 2 * r)[:, None, None] * np.eye(3)
    return a


class Checks:
    def __init__(self, verbose=False):
        self.passed, self.failed, self.verbose = 0, [], verbose

    def __call__(self, what, ok, detail=""):
        if self.verbose:
            note = " (%s)" % detail if detail else ""
            print("  %s %s%s" % ("ok  " if ok else "FAIL", what, note))
        if ok:
            self.passed += 1
        else:
            self.failed.append(what + (": " + detail if detail else ""))


def check_outputs(args, mesh, frames, curves, glyphs, picture):
    check = Checks(args.verbose)
    # The metric at the mesh vertices is the preset's closed form (it is evaluated there).
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    a_mesh = points_of(mesh, "MetricSqrt", (3, 3))
    err = np.abs(a_mesh - preset_metric(args.experiment, args.k, points, mesh.GetBounds())).max()
    check("MetricSqrt at the vertices is the preset's closed form", err < 1e-12,
          "max error %g" % err)

    # The voxel grid: cubic voxels, 2^(depth+1) of them along the longest side of the mesh's
    # bounding box, the other axes covered by as many as they need (README, "Command line").
    n = 2 ** (args.depth + 1)
    dims, spacing = frames.GetDimensions(), frames.GetSpacing()
    b = mesh.GetBounds()
    extent = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    check("voxel grid: cubic voxels, 2^(depth+1) along the longest side",
          max(dims) == n and dims[int(np.argmax(extent))] == n
          and spacing[0] == spacing[1] == spacing[2], "%s, spacing %s" % (dims, spacing))
    check("voxel grid covers the bounding box",
          all(dims[a] * spacing[a] >= extent[a] * (1 - 1e-12) for a in range(3)), str(dims))
    mask = points_of(frames, "Mask").astype(bool)
    check("some voxel centres lie in the domain", mask.any())
    if not args.mesh:
        check("every voxel centre of the cube is inside", mask.all())

    # F = A^-1 R with R a rotation: A F is orthonormal with determinant 1, i.e. the frame
    # vectors are g-orthonormal (F^T g F = I). To round-off: 1e-9 for double arrays, 1e-6 for the
    # float32 ones of the default compact storage (float's epsilon is 1.2e-7; docs/memory.md).
    f = points_of(frames, "Frame", (3, 3))[mask]
    r = points_of(frames, "Rotation", (3, 3))[mask]
    a = points_of(frames, "MetricSqrt", (3, 3))[mask]
    tol = 1e-9 if r.dtype == np.float64 and f.dtype == np.float64 else 1e-6
    f, r = f.astype(np.float64), r.astype(np.float64)
    eye = np.eye(3)
    err = np.abs(np.transpose(r, (0, 2, 1)) @ r - eye).max()
    check("Rotation is orthogonal", err < tol, "max |R^T R - I| %g" % err)
    err = np.abs(np.linalg.det(r) - 1).max()
    check("Rotation has determinant 1", err < tol, "max |det R - 1| %g" % err)
    err = np.abs(a @ f - r).max() / max(1.0, np.abs(r).max())
    check("Frame = A^-1 Rotation", err < tol, "max |A F - R| %g" % err)
    g = a @ a  # A is symmetric, g = A^2
    err = np.abs(np.transpose(f, (0, 2, 1)) @ g @ f - eye).max()
    check("frame vectors are g-orthonormal", err < 10 * tol, "max |F^T g F - I| %g" % err)
    check("masked voxels have zero frames", not points_of(frames, "Frame")[~mask].any())

    # Energy bookkeeping: the per-voxel energies sum to the total, the history ends there.
    final = field(frames, "FinalEnergy")
    energy = points_of(frames, "Energy")
    history = vtk_to_numpy(frames.GetFieldData().GetArray("EnergyHistory"))
    check("final energy is finite and >= 0", np.isfinite(final) and final >= -1e-12, str(final))
    check("per-voxel energies sum to FinalEnergy",
          abs(energy.sum() - final) <= 1e-9 * max(1.0, abs(final)),
          "%r vs %r" % (energy.sum(), final))
    check("EnergyHistory ends at FinalEnergy", len(history) > 0 and
          abs(history[-1] - final) <= 1e-12 * max(1.0, abs(final)))
    check("Iterations equals the history's length", field(frames, "Iterations") == len(history),
          "%g vs %d" % (field(frames, "Iterations"), len(history)))

    # The singularity graph: node vertices first, then one polyline per curve; consistent
    # counts, lengths and valences.
    nnodes = curves.GetNumberOfVerts()
    ncurves = curves.GetNumberOfLines()
    cells = curves.GetNumberOfCells()

    def cell_array(name):
        return vtk_to_numpy(curves.GetCellData().GetArray(name))[nnodes:] if cells else np.zeros(0)

    valence, types, lengths = cell_array("Valence"), cell_array("Type"), cell_array("Length")
    check("NumberOfCurves is the number of polylines", field(curves, "NumberOfCurves") == ncurves)
    check("one vertex per node", nnodes == field(curves, "Junctions") +
          field(curves, "BoundaryEnds") + field(curves, "InteriorEnds"))
    check("valence-3 count", field(curves, "Valence3Curves") == np.sum(valence == 3))
    check("valence-5 count", field(curves, "Valence5Curves") == np.sum(valence == 5))
    check("Valence is 3 for Type 1, 5 for Type 2, 0 otherwise",
          np.array_equal(valence, np.select([types == 1, types == 2], [3, 5], 0)))
    total = field(curves, "TotalLength")
    check("lengths sum to TotalLength", abs(lengths.sum() - total) <= 1e-9 * max(1.0, total))
    if ncurves:
        # Each polyline's Length is the sum of its segment lengths.
        xyz = vtk_to_numpy(curves.GetPoints().GetData()).astype(float)
        measured = []
        for c in range(nnodes, nnodes + ncurves):
            ids = [curves.GetCell(c).GetPointId(i)
                   for i in range(curves.GetCell(c).GetNumberOfPoints())]
            measured.append(np.linalg.norm(np.diff(xyz[ids], axis=0), axis=1).sum())
        err = np.abs(np.array(measured) - lengths).max()
        check("each curve's Length is its polyline length", err < 1e-9, "max error %g" % err)
        # Curves run on the voxel-corner lattice and may reach the voxel box's faces.
        box = vtk_to_numpy(frames.GetFieldData().GetArray("VoxelBounds"))
        lo, hi = box[0::2], box[1::2]
        check("curves lie inside the voxel box",
              np.all((xyz >= lo - 1e-12) & (xyz <= hi + 1e-12)))

    # The thesis's statements that hold at every depth.
    if args.experiment == "constant" and not args.mesh:
        # A = I on the cube: the constant axis-aligned field is optimal (energy 0, no curves).
        check("constant metric: energy 0", abs(final) < 1e-10, str(final))
        check("constant metric: no singular curves", ncurves == 0, str(ncurves))
        err = np.sort(np.abs(r), axis=2)[:, :, :2].max()
        check("constant metric: frames axis-aligned", err < 1e-6, "max off-axis %g" % err)
    worst_constant, worst_axis, tested = transport_checks(args, mesh, frames)
    # From depth 2 on, the cube always has pairs a tet away from the kinks.
    if tested[0] or (not args.mesh and args.depth >= 2):
        check("transports are the identity where A is constant (%d pairs)" % tested[0],
              tested[0] > 0 and worst_constant < 1e-12,
              "max |q - (1, 0, 0, 0)| %g" % worst_constant)
    if tested[1]:  # none at depth <= 2: the middle layer is within a tet of its kinks there
        check("layers2d: middle-layer transports rotate about y only (%d pairs)" % tested[1],
              worst_axis < 1e-12, "max |q_x|, |q_z| %g" % worst_axis)
    if glyphs is not None:
        # One box of 6 faces per sampled inside voxel.
        stride = glyph_stride(args.depth)
        sub = mask.reshape(dims[::-1])[::stride, ::stride, ::stride]  # (k, j, i): C reshape
        check("one glyph box per sampled voxel", glyphs.GetNumberOfCells() == 6 * sub.sum(),
              "%d cells for %d voxels" % (glyphs.GetNumberOfCells(), sub.sum()))
    if picture is not None:
        pixels = vtk_to_numpy(picture.GetPointData().GetScalars()).reshape(-1, 3)
        coloured = np.any(pixels != 255, axis=1).mean()
        check("the singularity picture is not blank", coloured > 0.001,
              "%.4f of the pixels differ from the background" % coloured)
    return check


def tet_classes(args, mesh):
    """Per tet of the mesh: `flat` (the piecewise-linear A is constant on it: all four vertex
    values equal, so curl A = 0 and W = 0) and `about_y` (Layers 2D only: A = diag(a, 1, a) with
    grad a along z, so curl A has the single entry (y, column 0) and W = 0 except W[0][1],
    MATH.md 2). Tets in one piece of a preset are flat or about_y; tets across its kinks (z = 1/3,
    2/3; r = 1/6, 1/3) are neither. For the recovered scheme (W solved per vertex from the curls
    averaged over the vertex's star) a tet only counts if every tet around its vertices does."""
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    tets = vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).reshape(-1, 4)
    a = points_of(mesh, "MetricSqrt", (9,))[tets]  # (tets, 4 vertices, 9)
    flat = np.all(a == a[:, :1], axis=(1, 2))
    about_y = np.zeros(len(tets), bool)
    if args.experiment == "layers2d":
        edges = points[tets[:, 1:]] - points[tets[:, :1]]
        grad = np.linalg.solve(edges, (a[:, 1:, 0] - a[:, :1, 0])[..., None])[..., 0]
        about_y = np.all(np.abs(grad[:, :2]) <= 1e-9 * (1 + np.abs(grad[:, 2:])), axis=1)
        about_y |= flat
    if args.scheme == "recovered":
        for good in (flat, about_y):
            star_ok = np.ones(len(points), bool)
            np.logical_and.at(star_ok, tets.ravel(), np.repeat(good, 4))
            good &= np.all(star_ok[tets], axis=1)
    return tets, points, flat, about_y


def pairs_touching(bad_boxes, frames, axis):
    """Boolean per voxel: does the segment from its centre to its +axis neighbour's meet one of
    the closed boxes (n, 6: xmin, xmax, ymin, ...)? Conservative: a tet's bounding box contains
    every piece of a segment that the walk can attribute to the tet."""
    dims = frames.GetDimensions()
    origin, spacing = np.array(frames.GetOrigin()), np.array(frames.GetSpacing())
    coords = [origin[d] + spacing[d] * np.arange(dims[d]) for d in range(3)]
    hit = np.zeros(dims[::-1], bool)  # indexed [k, j, i]: voxel i + nx (j + ny k)
    tol = 1e-12 * spacing.max()
    for box in bad_boxes:
        ranges = []
        for d in range(3):
            lo, hi = box[2 * d] - tol, box[2 * d + 1] + tol
            if d == axis:  # segment [c_i, c_i + h] overlaps [lo, hi]
                first = np.searchsorted(coords[d] + spacing[d], lo, side="left")
            else:  # the segment's fixed coordinate lies in [lo, hi]
                first = np.searchsorted(coords[d], lo, side="left")
            last = np.searchsorted(coords[d], hi, side="right")
            ranges.append(slice(first, last))
        hit[ranges[2], ranges[1], ranges[0]] = True
    return hit.ravel()


def transport_checks(args, mesh, frames):
    """Transports of the valid voxel pairs whose segment meets only tets where the scheme's W is
    known in closed form (tet_classes):
      - only flat tets: W = 0 along the segment and the transport is the identity;
      - (Layers 2D) only about_y tets: every step is a rotation about y, so is the transport.
    The other pairs cross the kinks, where the piecewise-linear A mixes the pieces and neither
    holds (by up to 0.4 in a quaternion component at depth 2): they are not tested. The centroid
    and piecewise-constant schemes (per-tet metrics) are only tested on flat tets.
    Returns (worst deviation from the identity, worst off-y component, (pairs, about-y pairs)).
    """
    tets, points, flat, about_y = tet_classes(args, mesh)
    corners = points[tets]
    boxes = np.stack([corners.min(axis=1), corners.max(axis=1)], axis=2).reshape(-1, 6)
    valid = points_of(frames, "PairValid", (3,)).astype(bool)
    check_y = args.experiment == "layers2d" and args.scheme in ("thesis", "recovered")
    worst_constant = worst_axis = 0.0
    tested = [0, 0]
    for axis, name in enumerate(("RotationXPlus", "RotationYPlus", "RotationZPlus")):
        q = points_of(frames, name, (4,))
        constant = valid[:, axis] & ~pairs_touching(boxes[~flat], frames, axis)
        if constant.any():
            worst_constant = max(worst_constant, np.abs(q[constant] - [1, 0, 0, 0]).max())
        tested[0] += int(constant.sum())
        if check_y:
            middle = valid[:, axis] & ~constant & ~pairs_touching(boxes[~about_y], frames, axis)
            if middle.any():
                worst_axis = max(worst_axis, np.abs(q[middle][:, [1, 3]]).max())
            tested[1] += int(middle.sum())
    return worst_constant, worst_axis, tested


def compare_with_cxx(check, directory, name, frames, curves):
    """The C++ example (mfExampleThesis) run with the same arguments wrote <directory>/<name>-*:
    both drive the same filters with the same settings, so the frames and curves must agree to
    round-off (they are in fact bit-identical; the tolerance only allows for a different
    thread-count reduction order)."""
    def read(reader_class, suffix):
        path = os.path.join(directory, name + suffix)
        if not os.path.isfile(path):
            check("C++ result %s exists" % path, False)
            return None
        reader = reader_class()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    theirs = read(vtkXMLImageDataReader, "-frames.vti")
    if theirs is not None:
        ours_scheme = frames.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0)
        cxx_scheme = theirs.GetFieldData().GetAbstractArray("ConnectionScheme")
        cxx_scheme = cxx_scheme.GetValue(0) if cxx_scheme is not None else "?"
        check("same connection scheme as the C++ example", ours_scheme == cxx_scheme,
              "%s here, %s there" % (ours_scheme, cxx_scheme))
        check("same voxel grid as the C++ example",
              theirs.GetDimensions() == frames.GetDimensions() and
              np.allclose(theirs.GetOrigin(), frames.GetOrigin(), rtol=0, atol=1e-15))
        for array in ("Frame", "Rotation", "Energy", "Constraint"):
            ours, cxx = points_of(frames, array), points_of(theirs, array)
            err = np.abs(ours.astype(float) - cxx).max() if ours.shape == cxx.shape else np.inf
            check("%s equals the C++ example's" % array,
                  err <= 1e-12 * max(1.0, np.abs(cxx).max()), "max difference %g" % err)
        for key in ("Iterations", "FinalEnergy"):
            a, b = field(frames, key), field(theirs, key)
            check("%s equals the C++ example's" % key, abs(a - b) <= 1e-12 * max(1.0, abs(b)),
                  "%r vs %r" % (a, b))
    theirs = read(vtkXMLPolyDataReader, "-singularities.vtp")
    if theirs is not None:
        for key in ("NumberOfCurves", "Valence3Curves", "Valence5Curves", "TotalLength"):
            a, b = field(curves, key), field(theirs, key)
            check("%s equals the C++ example's" % key, abs(a - b) <= 1e-12 * max(1.0, abs(b)),
                  "%r vs %r" % (a, b))


def scheme_of(frames_file):
    """The ConnectionScheme (field data) of a frames .vti, or None."""
    reader = vtkXMLImageDataReader()
    reader.SetFileName(frames_file)
    reader.Update()
    array = reader.GetOutput().GetFieldData().GetAbstractArray("ConnectionScheme")
    scheme = array.GetValue(0) if array is not None and array.GetNumberOfValues() else None
    return scheme if scheme in SCHEMES else None


def glyph_stride(depth):
    return 1 << (depth - 2) if depth >= 2 else 1  # about 8 glyphs along each axis


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--experiment", choices=sorted(PRESETS), default="layers2d")
    parser.add_argument("--k", type=float, default=10.0,
                        help="layer contrast of the layered and radial presets (default 10)")
    parser.add_argument("--depth", type=int, default=4,
                        help="2^(depth+1) cubic voxels along the longest side (default 4: "
                             "32^3 on the cube)")
    parser.add_argument("--steps", type=int, default=300,
                        help="maximum diffusion steps per grid level (default 300)")
    parser.add_argument("--mesh", help="a Medit .mesh or VTK .vtu tetrahedral mesh instead of the"
                        " unit cube")
    parser.add_argument("--scheme", choices=list(SCHEMES),
                        help="discretisation of the connection W (default: the C++ run's with "
                        "--compare-with, else %s as in mfExampleThesis; recovered: vertex-"
                        "recovered W, O(h^2))" % DEFAULT_SCHEME)
    parser.add_argument("--cell-metric", choices=list(CELL_METRICS), default="mean",
                        help="piecewise-constant scheme: each tet's metric from the vertex values,"
                        " their mean (default) or the metric with their edge lengths")
    parser.add_argument("--max-volume", type=float, default=1e-4,
                        help="TetGen's tet volume bound for the unit cube (default 1e-4)")
    parser.add_argument("--out", default=".", help="output folder (created if needed)")
    parser.add_argument("--no-render", action="store_true", help="skip the PNG pictures")
    parser.add_argument("--compare-with", metavar="DIR",
                        help="also check that the C++ example's files of the same run in DIR "
                        "hold the same frames and curves")
    parser.add_argument("--verbose", action="store_true", help="list every check")
    args = parser.parse_args(argv)
    if not 0 <= args.depth <= 8:
        parser.error("--depth must be in 0..8 (depth 8 is 512^3 voxels)")
    if args.steps < 1:
        parser.error("--steps must be >= 1")
    if not (np.isfinite(args.k) and args.k > 0):
        parser.error("--k must be finite and > 0")
    if args.mesh and not os.path.isfile(args.mesh):
        parser.error("no such mesh file: %s" % args.mesh)
    if not args.no_render and needs_x_display() and not x_display_opens():
        # VTK's X render window would abort the process at the first Render().
        parser.error("cannot open the X display %r: rendering needs one (run under xvfb-run -a) "
                     "or pass --no-render" % os.environ.get("DISPLAY", ""))
    os.makedirs(args.out, exist_ok=True)
    name = experiment_name(args)
    if args.scheme is None:
        # Reproduce the C++ run being compared with, whatever scheme it used.
        cxx = os.path.join(args.compare_with or "", name + "-frames.vti")
        args.scheme = scheme_of(cxx) if args.compare_with and os.path.isfile(cxx) else None
        args.scheme = args.scheme or DEFAULT_SCHEME
    if args.cell_metric != "mean" and SCHEMES[args.scheme] != SCHEMES["piecewise-constant"]:
        parser.error("--cell-metric applies to --scheme piecewise-constant only")

    vtkSMPTools.SetBackend("STDThread")
    prefix = os.path.join(args.out, name)
    stages = build_pipeline(args)
    errors = PipelineErrors()
    errors.watch(*stages)
    start = time.perf_counter()
    stages[-1].Update()
    elapsed = time.perf_counter() - start
    _, metric, _, frames_filter, singularities = stages
    finished = singularities.GetOutput().GetFieldData().GetArray("NumberOfCurves") is not None
    if errors.messages or not finished:
        print("the pipeline failed:\n  " + "\n  ".join(errors.messages or ["no output"]),
              file=sys.stderr)
        return 1

    mesh, frames, curves = metric.GetOutput(), frames_filter.GetOutput(), singularities.GetOutput()
    write(vtkXMLUnstructuredGridWriter, mesh, prefix + "-mesh.vtu")
    write(vtkXMLImageDataWriter, frames, prefix + "-frames.vti")
    write(vtkXMLPolyDataWriter, curves, prefix + "-singularities.vtp")

    glyphs = picture = None
    if not args.no_render:
        b = mesh.GetBounds()
        size = b[1] - b[0]
        stride = glyph_stride(args.depth)
        renderer = vtkRenderer()
        add_metric_slice(renderer, mesh, 1, 0)  # the plane y = centre, coloured by A_xx
        render_png(renderer, prefix + "-metric.png")
        renderer = vtkRenderer()
        glyphs = add_frame_glyphs(renderer, frames, stride)
        render_png(renderer, prefix + "-glyphs.png")
        glyphs = glyphs.GetOutput()
        renderer = vtkRenderer()
        add_streamlines(renderer, frames, 0, 2 * stride)
        render_png(renderer, prefix + "-streamlines.png")
        renderer = vtkRenderer()
        add_singularity_tubes(renderer, curves, 0.006 * size)
        add_outline(renderer, mesh)
        picture = render_png(renderer, prefix + "-singularities.png")

    print("%s, pipeline %.3g s -> %s-*" % (summary(name, frames, curves), elapsed, prefix))

    check = check_outputs(args, mesh, frames, curves, glyphs, picture)
    if args.compare_with:
        compare_with_cxx(check, args.compare_with, name, frames, curves)
    if check.failed:
        print("checks: %d passed, %d FAILED:\n  %s" % (
            check.passed, len(check.failed), "\n  ".join(check.failed)), file=sys.stderr)
        return 1
    print("checks: %d passed" % check.passed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
