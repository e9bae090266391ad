"""Picture of a designed metric and its frame field: left, the frames (glyph boxes, sized by the
metric) on the middle slab of the voxel grid over the size field h on the same plane; right, the
curvature map (holonomy per unit area) on that plane, log scale.

    pvbatch scripts/plot-metric-design.py METRIC.vtu FRAMES.vti OUT.png --plugin PLUGIN.so
            [--title TEXT] [--axis x|y|z]

METRIC.vtu is the output of `metricfields metric ... --curvature` (point array MetricSqrt, cell
array Curvature); FRAMES.vti the output of `metricfields frames`.
"""
import argparse

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from paraview.simple import (Calculator, ColorBy, CreateView, ExtractSubset, GetColorTransferFunction,
                             LoadPlugin, OpenDataFile, SaveScreenshot, Show, Slice, Text)
import paraview.simple as pvs

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("metric")
parser.add_argument("frames")
parser.add_argument("png")
parser.add_argument("--plugin", required=True, help="the MetricFields ParaView plugin (.so)")
parser.add_argument("--title", default="")
parser.add_argument("--axis", default="y", choices="xyz")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
axis = "xyz".index(args.axis)
normal = [0.0, 0.0, 0.0]
normal[axis] = 1.0

metric = OpenDataFile(args.metric)
metric.UpdatePipeline()
bounds = metric.GetDataInformation().GetBounds()
centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]

frames = OpenDataFile(args.frames)
frames.UpdatePipeline()
extent = list(frames.GetDataInformation().GetExtent())
middle = (extent[2 * axis] + extent[2 * axis + 1]) // 2
extent[2 * axis] = extent[2 * axis + 1] = middle
slab = ExtractSubset(Input=frames, VOI=extent)
# The planes lie one voxel behind the glyphs' centres (the camera looks from +axis), so that the
# colour does not hide the boxes.
image = frames.GetClientSideObject().GetOutputDataObject(0)
plane_at = list(centre)
plane_at[axis] = image.GetOrigin()[axis] + (middle - 1.0) * image.GetSpacing()[axis]

views = []
for panel in ("size", "curvature"):
    view = CreateView("RenderView")
    view.ViewSize = [700, 650]
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    plane = Slice(Input=metric)
    plane.SliceType.Origin = plane_at
    plane.SliceType.Normal = normal
    if panel == "size":
        size = Calculator(Input=plane, ResultArrayName="Size", Function="1/MetricSqrt_0")
        display = Show(size, view)
        ColorBy(display, ("POINTS", "Size"))
        lut = GetColorTransferFunction("Size")
        lut.ApplyPreset("Cool to Warm", True)
        display.SetScalarBarVisibility(view, True)
        bar = pvs.GetScalarBar(lut, view)
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        glyphs = FrameGlyphs(Input=slab, Stride=1, ScaleFactor=0.8)
        glyphs.FrameArray = ["POINTS", "Frame"]  # not MetricSqrt, the other 9-component array
        glyphDisplay = Show(glyphs, view)
        glyphDisplay.ColorArrayName = ["POINTS", ""]
        glyphDisplay.DiffuseColor = [0.2, 0.2, 0.2]
        label = "size h and frames"
    else:
        display = Show(plane, view)
        ColorBy(display, ("CELLS", "Curvature"))
        lut = GetColorTransferFunction("Curvature")
        lut.ApplyPreset("Inferno (matplotlib)", True)
        lut.UseLogScale = 1
        # Sliver tets have a large discrete curvature over a tiny volume: colour by the 2nd to
        # 98th percentiles so that they do not flatten the map.
        values = vtk_to_numpy(pvs.servermanager.Fetch(plane).GetCellData().GetArray("Curvature"))
        lo, hi = np.percentile(values[values > 0], [2, 98])
        lut.RescaleTransferFunction(lo, hi)
        display.SetScalarBarVisibility(view, True)
        bar = pvs.GetScalarBar(lut, view)
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        label = "curvature (rad per unit area)"
    text = Show(Text(Text=(args.title + ": " if args.title else "") + label), view)
    text.FontSize = 16
    text.Color = [0, 0, 0]
    view.CameraPosition = [centre[i] + 4 * normal[i] * (bounds[2 * axis + 1] - bounds[2 * axis]) for i in range(3)]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 0, 1] if axis != 2 else [0, 1, 0]
    view.ResetCamera()
    views.append(view)

layout = pvs.CreateLayout("design")
layout.SplitHorizontal(0, 0.5)
layout.AssignView(1, views[0])
layout.AssignView(2, views[1])
layout.SetSize(1400, 650)
SaveScreenshot(args.png, layout, ImageResolution=[1400, 650])
