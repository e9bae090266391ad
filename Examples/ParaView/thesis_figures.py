"""The thesis's figure set (MATH.md section 7) in a ParaView session, with the MetricFields plugin.

    xvfb-run -a pvbatch Examples/ParaView/thesis_figures.py --out results --depth 4

For each experiment -- the 2D analogue with k = 10 and k = 4, the isotropic layers and the radial
layers (k = 10) on the unit cube -- the script builds the plugin's pipeline

    TetGen Box -> Metric Field -> Rotation Coefficients -> Frame Field -> Singularities
                                                                       -> Frame Glyphs

and saves three screenshots to <out>/pv-<name>-{metric,glyphs,singularities}.png: a slice of the
metric component A_xx through the cube's centre (normal y), the frame glyphs (subsampled to about
8 per axis, faces coloured by frame axis) and the singularity graph as tubes coloured by valence
(3 red, 5 blue, other types yellow) inside the cube's outline. It prints one line per experiment
with the numbers fetched from the server, and exits with status 1 if a stage produced nothing,
the glyph count is not one box per sampled inside voxel, a valence is not 0, 3 or 5, or a
screenshot is blank.

In the GUI, the same script runs from View > Python Shell > Run Script (the arguments then take
their defaults; set METRICFIELDS_PLUGIN if the plugin is not in build/). Options:
  --out DIR            output folder (default results)
  --depth D            voxel grid depth, 2^(D+1) voxels per axis (default 4)
  --steps N            maximum diffusion steps per grid level (default 300)
  --experiments LIST   comma-separated subset of layers2d-k10,layers2d-k4,layers-iso,radial
  --scheme S           recovered (default), thesis, centroid (old name: constant) or
                       piecewise-constant: the connection's
                       discretisation (Rotation Coefficients' Scheme)
  --plugin FILE        the plugin (default $METRICFIELDS_PLUGIN, else
                       build/lib/paraview-5.11/plugins/MetricFields/MetricFields.so)
"""
import argparse
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "Examples", "Python"))
from thesis_common import needs_x_display, summary, x_display_opens  # noqa: E402
DEFAULT_PLUGIN = os.path.join(REPO, "build", "lib", "paraview-5.11", "plugins", "MetricFields",
                              "MetricFields.so")

# name -> (the Metric Field's Preset entry, K)
EXPERIMENTS = {
    "layers2d-k10": ("Layers 2D", 10.0),
    "layers2d-k4": ("Layers 2D", 4.0),
    "layers-iso": ("Layers Isotropic", 10.0),
    "radial": ("Radial", 10.0),
}

# --scheme -> the Rotation Coefficients' Scheme entry
SCHEMES = {"thesis": "Thesis", "recovered": "Recovered", "centroid": "Centroid",
           "piecewise-constant": "Piecewise Constant", "constant": "Centroid"}

RESOLUTION = [800, 640]


def parse_arguments():
    parser = argparse.ArgumentParser(description="The thesis's figures with the MetricFields "
                                     "ParaView plugin")
    parser.add_argument("--out", default="results")
    parser.add_argument("--depth", type=int, default=4)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--experiments", default=",".join(EXPERIMENTS))
    # The vertex-recovered W (second order in every direction), as the C++ and Python examples.
    parser.add_argument("--scheme", choices=list(SCHEMES), default="recovered")
    parser.add_argument("--plugin", default=os.environ.get("METRICFIELDS_PLUGIN", DEFAULT_PLUGIN))
    # In the GUI's Python shell sys.argv is [''] or absent: take the defaults.
    args = parser.parse_args(getattr(sys, "argv", [""])[1:])
    args.experiments = [e for e in args.experiments.split(",") if e]
    unknown = [e for e in args.experiments if e not in EXPERIMENTS]
    if unknown:
        parser.error("unknown experiment(s) %s (choose from %s)"
                     % (unknown, ", ".join(EXPERIMENTS)))
    if not 0 <= args.depth <= 7:
        parser.error("--depth must be in 0..7")
    if args.steps < 1:
        parser.error("--steps must be >= 1")
    if needs_x_display() and not x_display_opens():
        # ParaView's X render window would abort the process at the first render.
        parser.error("cannot open the X display %r: run under xvfb-run -a"
                     % os.environ.get("DISPLAY", ""))
    if not os.path.isfile(args.plugin):
        parser.error("plugin not found: %s (build it, or pass --plugin / set METRICFIELDS_PLUGIN)"
                     % args.plugin)
    return args


def new_view():
    """A render view with the examples' fixed camera direction (1, -1.6, 0.9), z up."""
    view = CreateView("RenderView")
    view.ViewSize = RESOLUTION
    view.Background = [1.0, 1.0, 1.0]
    # ParaView 5.11 draws the palette's background unless told to use the view's own.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 0
    return view


def save(view, path):
    view.CameraPosition = [1.0, -1.6, 0.9]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    GetActiveCamera().Zoom(1.05)
    Render(view)
    SaveScreenshot(path, view, ImageResolution=RESOLUTION)
    Delete(view)


def categorical_lut(array_name, colours, display, view, title):
    """A lookup table that shows the integer values of `colours` ({value: (label, (r, g, b))})
    as categories, like the C++ scenes' indexed tables, with its legend."""
    lut = GetColorTransferFunction(array_name)
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [t for value in sorted(colours) for t in (str(value), colours[value][0])]
    lut.IndexedColors = [c for value in sorted(colours) for c in colours[value][1]]
    legend(lut, display, view, title)
    return lut


def legend(lut, display, view, title):
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]


def outline(source, view):
    box = Outline(Input=source)
    display = Show(box, view)
    display.DiffuseColor = display.AmbientColor = [0.2, 0.2, 0.2]
    display.LineWidth = 2.0
    return box


def run_experiment(name, box, args):
    preset, k = EXPERIMENTS[name]
    metric = MetricField(Input=box, Source="Preset", Preset=preset, K=k)
    metric.UpdatePipeline()  # so that the array lists below see MetricSqrt
    coefficients = RotationCoefficients(Input=metric, Depth=args.depth,
                                        Scheme=SCHEMES[args.scheme])
    coefficients.MetricArray = ["POINTS", "MetricSqrt"]
    frames = FrameField(Input=coefficients, BoundaryMesh=metric,
                        MaximumIterations=args.steps)
    singularities = Singularities(Input=frames)
    singularities.UpdatePipeline()
    frames_data = servermanager.Fetch(frames)
    curves = servermanager.Fetch(singularities)
    if frames_data.GetNumberOfPoints() == 0 or curves.GetFieldData().GetArray(
            "NumberOfCurves") is None:
        raise RuntimeError("%s: the pipeline produced no frames or no singularity output "
                           "(see the errors above)" % name)
    prefix = os.path.join(args.out, "pv-%s-d%d" % (name, args.depth))

    # 1. A slice of A_xx through the centre, normal y (the layers show as bands in z).
    view = new_view()
    cut = Slice(Input=metric)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5, 0.5, 0.5]
    cut.SliceType.Normal = [0.0, 1.0, 0.0]
    display = Show(cut, view)
    display.Ambient, display.Diffuse = 1.0, 0.0  # unlit: the colours read off the legend
    ColorBy(display, ("POINTS", "MetricSqrt", "0"))
    lut = GetColorTransferFunction("MetricSqrt")
    lut.VectorMode = "Component"
    lut.VectorComponent = 0
    lut.ApplyPreset("Rainbow Uniform", True)
    display.RescaleTransferFunctionToDataRange(False, True)
    legend(lut, display, view, "A_xx")
    outlines = [outline(metric, view)]
    save(view, prefix + "-metric.png")

    # 2. Frame glyphs, about 8 per axis.
    view = new_view()
    stride = 1 << (args.depth - 2) if args.depth >= 2 else 1  # about 8 glyphs per axis
    glyphs = FrameGlyphs(Input=frames, Stride=stride)
    glyphs.FrameArray = ["POINTS", "Frame"]
    display = Show(glyphs, view)
    ColorBy(display, ("CELLS", "FrameAxis"))
    categorical_lut("FrameAxis", {0: ("F e1", (0.85, 0.25, 0.2)), 1: ("F e2", (0.3, 0.7, 0.3)),
                                  2: ("F e3", (0.25, 0.4, 0.85))}, display, view, "face normal")
    outlines.append(outline(frames, view))
    save(view, prefix + "-glyphs.png")
    glyph_cells = servermanager.Fetch(glyphs).GetNumberOfCells()

    # 3. The singularity graph: tubes coloured by valence.
    view = new_view()
    tubes = Tube(Input=singularities, Radius=0.006, NumberofSides=12, Capping=1)
    display = Show(tubes, view)
    ColorBy(display, ("CELLS", "Valence"))
    categorical_lut("Valence", {0: ("other type", (0.95, 0.8, 0.1)),
                                3: ("valence 3", (0.85, 0.15, 0.15)),
                                5: ("valence 5", (0.15, 0.3, 0.85))}, display, view, "Valence")
    outlines.append(outline(metric, view))
    save(view, prefix + "-singularities.png")

    print("%s, %d glyph faces -> %s-*.png" % (summary(name, frames_data, curves), glyph_cells,
                                              prefix))
    # One box (6 faces) per sampled voxel inside the domain; voxel (i, j, k) is point
    # i + nx (j + ny k), so the C-order reshape is indexed [k, j, i].
    nx, ny, nz = frames_data.GetDimensions()
    mask = vtk_to_numpy(frames_data.GetPointData().GetArray("Mask")).reshape(nz, ny, nx)
    expected = 6 * int(np.count_nonzero(mask[::stride, ::stride, ::stride]))
    if glyph_cells != expected or expected == 0:
        raise RuntimeError("%s: %d glyph faces, expected %d" % (name, glyph_cells, expected))
    valence = curves.GetCellData().GetArray("Valence")
    if valence is not None and not set(vtk_to_numpy(valence).tolist()) <= {0, 3, 5}:
        raise RuntimeError("%s: valences other than 0, 3, 5" % name)
    # Consumers first: a proxy is deleted after everything that reads it.
    for proxy in outlines + [tubes, glyphs, cut, singularities, frames, coefficients, metric]:
        Delete(proxy)
    return prefix


def check_screenshot(path):
    """The PNG exists, has the requested size and is not just the white background."""
    if not os.path.isfile(path):
        raise RuntimeError("screenshot not written: %s" % path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if list(image.GetDimensions()[:2]) != RESOLUTION:
        raise RuntimeError("%s is %s, not %s" % (path, image.GetDimensions()[:2], RESOLUTION))
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    drawn = np.any(pixels < 250, axis=1).mean()
    if drawn < 0.005:
        raise RuntimeError("%s is blank (%.4f of the pixels drawn)" % (path, drawn))


def main():
    args = parse_arguments()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    os.makedirs(args.out, exist_ok=True)
    # One TetGen mesh of the unit cube for all experiments (the examples' 1e-4 volume bound, so
    # the numbers match the C++ and Python examples').
    box = TetGenBox(MaxVolume=1e-4)
    for name in args.experiments:
        prefix = run_experiment(name, box, args)
        for kind in ("metric", "glyphs", "singularities"):
            check_screenshot("%s-%s.png" % (prefix, kind))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as error:
        print("error:", error, file=sys.stderr)
        sys.exit(1)
