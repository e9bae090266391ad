"""Renders a singular graph (the output of `metricfields singularities` / `run`): curves as tubes
coloured by valence (3 red, 5 blue, half turn green, other yellow), junctions as black spheres,
boundary ends white, interior ends (defects) magenta, and the domain's boundary translucent; tubes
and spheres in proportion to the part.

    pvbatch scripts/plot-singular-graph.py SING.vtp OUT.png [--mesh MESH.vtu] [--title TEXT] [--top]

--top looks down the z axis (parallel projection), for graphs that should be symmetric about it.
"""
import argparse

from paraview.simple import (CellDatatoPointData, ColorBy, CreateView, ExtractSurface, Glyph, GetColorTransferFunction,
                             OpenDataFile, SaveScreenshot, Show, Text, Threshold, Tube)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("curves")
parser.add_argument("png")
parser.add_argument("--mesh", help="the tet mesh (mesh.vtu of a run) to draw translucent")
parser.add_argument("--title", default="")
parser.add_argument("--top", action="store_true", help="view down the z axis, parallel projection")
args = parser.parse_args()

view = CreateView("RenderView")
view.ViewSize = [900, 800]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0

graph = OpenDataFile(args.curves)
mesh = OpenDataFile(args.mesh) if args.mesh else None
# Tubes and spheres in proportion to the part (the mesh's bounding box, else the graph's): 0.012
# and 0.05 on the unit ball, whose diagonal is 2 sqrt(3).
(mesh or graph).UpdatePipeline()
b = (mesh or graph).GetDataInformation().GetBounds()
diagonal = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5 or 1.0
lines = Threshold(Input=graph, Scalars=["CELLS", "NodeType"])
lines.LowerThreshold, lines.UpperThreshold = -1, -1
tubes = Tube(Input=ExtractSurface(Input=lines), Radius=0.0035 * diagonal, NumberofSides=12)
display = Show(tubes, view)
ColorBy(display, ("CELLS", "Type"))
lut = GetColorTransferFunction("Type")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["1", "valence 3", "2", "valence 5", "3", "half turn", "5", "other"]
lut.IndexedColors = [0.85, 0.15, 0.15, 0.15, 0.3, 0.85, 0.1, 0.6, 0.2, 0.95, 0.8, 0.1]

nodes = Threshold(Input=graph, Scalars=["CELLS", "NodeType"])
nodes.LowerThreshold, nodes.UpperThreshold = 0, 2
spheres = Glyph(Input=CellDatatoPointData(Input=nodes), GlyphType="Sphere", ScaleArray=["POINTS", "No scale array"],
                ScaleFactor=0.0145 * diagonal, GlyphMode="All Points")
nodeDisplay = Show(spheres, view)
ColorBy(nodeDisplay, ("POINTS", "NodeType"))
nodeLut = GetColorTransferFunction("NodeType")
nodeLut.InterpretValuesAsCategories = 1
nodeLut.Annotations = ["0", "junction", "1", "boundary end", "2", "interior end"]
nodeLut.IndexedColors = [0.1, 0.1, 0.1, 0.75, 0.75, 0.75, 0.9, 0.1, 0.9]

if args.mesh:
    surface = Show(ExtractSurface(Input=mesh), view)
    surface.Opacity = 0.12
    surface.DiffuseColor = [0.5, 0.6, 0.7]
    surface.AmbientColor = [0.5, 0.6, 0.7]
if args.title:
    title = Show(Text(Text=args.title), view)
    title.FontSize = 18
    title.Color = [0, 0, 0]
view.ResetCamera()
camera = view.GetActiveCamera()
if args.top:
    view.CameraParallelProjection = 1
    bounds = graph.GetDataInformation().GetBounds()
    centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], centre[1], centre[2] + 10]
    view.CameraViewUp = [0, 1, 0]
else:
    camera.Azimuth(30)
    camera.Elevation(20)
view.ResetCamera()
SaveScreenshot(args.png, view, ImageResolution=[900, 800])
