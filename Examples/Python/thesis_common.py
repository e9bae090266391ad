"""What the thesis example scripts share: Examples/Python/thesis_experiments.py imports it
directly, Examples/ParaView/thesis_figures.py through sys.path (plain Python and vtkmodules only,
so pvbatch and pvpython import it without the metricfields package).

Debian's VTK renders through X (vtkXOpenGLRenderWindow), and its X render window aborts the whole
process at the first Render() when $DISPLAY is unset or its server is gone; the scripts ask Xlib
first and exit with a clear message instead.
"""
import os


def needs_x_display():
    """True when this VTK renders through X (Debian's ParaView build), not EGL or OSMesa."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    return vtkRenderWindow().GetClassName() == "vtkXOpenGLRenderWindow"


def x_display_opens():
    """Whether Xlib can connect to $DISPLAY (unset, or a server that is gone, makes VTK abort)."""
    import ctypes
    import ctypes.util
    name = ctypes.util.find_library("X11")
    if name is None:
        return bool(os.environ.get("DISPLAY"))  # cannot ask Xlib: trust the variable
    xlib = ctypes.CDLL(name)
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = xlib.XOpenDisplay(None)
    if not display:
        return False
    xlib.XCloseDisplay(display)
    return True


def field(data, name):
    """The first value of the field-data array `name` of a VTK dataset, NaN if it has none."""
    array = data.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None else float("nan")


def summary(name, frames, curves):
    """The start of a run's summary line, in the words of the C++ example mfExampleThesis."""
    return ("%s: %d voxels, %d iterations, final energy %.6g, %d singular curves (%d valence 3, "
            "%d valence 5), total length %.6g" % (
                name, frames.GetNumberOfPoints(), field(frames, "Iterations"),
                field(frames, "FinalEnergy"), field(curves, "NumberOfCurves"),
                field(curves, "Valence3Curves"), field(curves, "Valence5Curves"),
                field(curves, "TotalLength")))
