"""Whether the examples can render: shared by Examples/Python/thesis_experiments.py and, through
sys.path, Examples/ParaView/thesis_figures.py (plain Python, so pvbatch and pvpython import it too).

Debian's VTK renders through X (vtkXOpenGLRenderWindow), and its X render window aborts the whole
process at the first Render() when $DISPLAY is unset or its server is gone; the examples ask Xlib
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
