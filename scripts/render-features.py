"""Renders a run's classified sharp features and singular curves over its boundary surface.

    xvfb-run -a /usr/bin/python3 scripts/render-features.py RUN/mesh.vtu RUN/features.vtp \
        SINGULARITIES.vtp OUT.png [azimuth elevation]

Feature edges: convex red, concave blue, corners yellow balls (FeatureKind of features.vtp);
singular curves: valence 3 green, valence 5 magenta, other black (Valence of the curves).
"""
import sys

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkThreshold, vtkTubeFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter, vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the rendering backend)

mesh_file, features_file, curves_file, out = sys.argv[1:5]
azimuth = float(sys.argv[5]) if len(sys.argv) > 5 else 30
elevation = float(sys.argv[6]) if len(sys.argv) > 6 else 20


def read(reader, name):
    reader.SetFileName(name)
    reader.Update()
    return reader.GetOutput()


mesh = read(vtkXMLUnstructuredGridReader(), mesh_file)
surface = vtkDataSetSurfaceFilter()
surface.SetInputData(mesh)
surface.Update()
size = mesh.GetLength()

ren = vtkRenderer()
ren.SetBackground(1, 1, 1)


def plain(port, color, opacity=1.0):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(port)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    actor.GetProperty().SetOpacity(opacity)
    ren.AddActor(actor)


plain(surface.GetOutputPort(), (0.8, 0.8, 0.8), 0.25)


def tubes(poly, radius, array, table):
    t = vtkTubeFilter()
    t.SetInputData(poly)
    t.SetRadius(radius)
    t.SetNumberOfSides(8)
    mm = vtkPolyDataMapper()
    mm.SetInputConnection(t.GetOutputPort())
    mm.SetScalarModeToUseCellFieldData()
    mm.SelectColorArray(array)
    mm.SetLookupTable(table)
    mm.SetScalarRange(0, table.GetNumberOfTableValues() - 1)
    mm.SetColorModeToMapScalars()  # FeatureKind is unsigned char: not direct colours
    mm.ScalarVisibilityOn()
    act = vtkActor()
    act.SetMapper(mm)
    ren.AddActor(act)


def table(colors):
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(len(colors))
    for i, c in enumerate(colors):
        lut.SetTableValue(i, c[0], c[1], c[2], 1)
    lut.Build()
    return lut


features = read(vtkXMLPolyDataReader(), features_file)
alive = []


def kinds(low, high):
    """The cells of features.vtp whose FeatureKind is in [low, high], as polydata."""
    th = vtkThreshold()
    th.SetInputData(features)
    th.SetInputArrayToProcess(0, 0, 0, 1, "FeatureKind")
    th.SetLowerThreshold(low)
    th.SetUpperThreshold(high)
    geometry = vtkGeometryFilter()
    geometry.SetInputConnection(th.GetOutputPort())
    geometry.Update()
    alive.append(geometry)  # an output port does not keep its filter alive
    return geometry


grey = (0.5, 0.5, 0.5)
tubes(kinds(1, 2).GetOutput(), 0.002 * size, "FeatureKind",
      table([grey, (0.85, 0.1, 0.1), (0.1, 0.3, 0.9)]))
ball = vtkSphereSource()
ball.SetRadius(0.006 * size)
g = vtkGlyph3D()
g.SetInputConnection(kinds(5, 5).GetOutputPort())
g.SetSourceConnection(ball.GetOutputPort())
g.ScalingOff()
plain(g.GetOutputPort(), (0.95, 0.8, 0.1))

curves = read(vtkXMLPolyDataReader(), curves_file)
# Valence 3 -> 1, 5 -> 2, anything else -> 0.
val = curves.GetCellData().GetArray("Valence")
code = vtkIntArray()
code.SetName("Code")
for i in range(curves.GetNumberOfCells()):
    v = int(val.GetTuple1(i)) if val else 0
    code.InsertNextValue(1 if v == 3 else 2 if v == 5 else 0)
curves.GetCellData().AddArray(code)
tubes(curves, 0.004 * size, "Code",
      table([(0, 0, 0), (0.1, 0.7, 0.2), (0.8, 0.1, 0.8)]))

win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.AddRenderer(ren)
win.SetSize(1200, 900)
ren.ResetCamera()
ren.GetActiveCamera().Azimuth(azimuth)
ren.GetActiveCamera().Elevation(elevation)
ren.ResetCamera()
ren.GetActiveCamera().Zoom(1.3)
win.Render()
w2i = vtkWindowToImageFilter()
w2i.SetInput(win)
w2i.Update()
png = vtkPNGWriter()
png.SetFileName(out)
png.SetInputConnection(w2i.GetOutputPort())
png.Write()
print("wrote", out)
