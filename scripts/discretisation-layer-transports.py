"""+x transports of a layered preset (2D analogue or isotropic layers, contrast K) against the
closed form, per coefficients image. Both metrics are conformal in the xz-plane with u = log h(z),
h = 1 below z = 1/3, 3 z (k - 1) - k + 2 between, k above; z is constant along a +x segment, so
the exact transport turns frames about y by u'(z) d (d the voxel size; u' = 3 (k - 1) / h in
the middle third, 0 outside; MATH.md 2, docs/frames-layers2d.md).
Columns: scheme, +x pairs, mean |angle - exact| over all pairs (deg), the same within 0.05 of
the kinks z = 1/3, 2/3 and elsewhere, mean angle / exact angle in 0.4 < z < 0.6, mean |y
component| of the rotation axis there; mean and max angle of the +z transports (exact: the
identity, grad u is along z) and, for the 2D analogue, of the +y transports (exact: the identity,
the metric is a product with the flat y line).
    /usr/bin/python3 scripts/discretisation-layer-transports.py K COEFFS.vti [COEFFS.vti ...]

COEFFS.vti: `metricfields coefficients` of a mesh of the unit cube with `metricfields metric
--preset layers2d|layers-iso --k K` (docs/discretisation.md section 2 has the commands).
"""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

k = float(sys.argv[1])
for path in sys.argv[2:]:
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    pd = img.GetPointData()
    q = vtk_to_numpy(pd.GetArray("RotationXPlus"))
    valid = vtk_to_numpy(pd.GetArray("PairValid"))[:, 0] > 0
    z = np.array([img.GetPoint(i)[2] for i in range(img.GetNumberOfPoints())])
    d = img.GetSpacing()[0]
    angle = 2 * np.arccos(np.clip(np.abs(q[:, 0]), 0, 1))
    h = np.clip(3 * z * (k - 1) - k + 2, 1, k)
    middle3 = (z > 1 / 3) & (z < 2 / 3)
    exact = np.where(middle3, 3 * (k - 1) / h * d, 0.0)
    err = np.degrees(np.abs(angle - exact))
    kink = (np.abs(z - 1 / 3) < 0.05) | (np.abs(z - 2 / 3) < 0.05)
    mid = valid & (z > 0.4) & (z < 0.6)
    axis_y = np.abs(q[mid, 2]) / np.maximum(np.linalg.norm(q[mid, 1:], axis=1), 1e-300)
    def stats(array, axis):
        qq = vtk_to_numpy(pd.GetArray(array))
        ok = vtk_to_numpy(pd.GetArray("PairValid"))[:, axis] > 0
        a = np.degrees(2 * np.arccos(np.clip(np.abs(qq[ok, 0]), 0, 1)))
        return a.mean(), a.max()

    zs, ys = stats("RotationZPlus", 2), stats("RotationYPlus", 1)
    name = img.GetFieldData().GetAbstractArray("ConnectionScheme").GetValue(0)
    cm = img.GetFieldData().GetAbstractArray("CellMetric")
    if cm is not None:
        name += " (" + cm.GetValue(0) + ")"
    print("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f / %.2f | %.3f / %.2f |" % (
        name, valid.sum(), err[valid].mean(), err[valid & kink].mean(), err[valid & ~kink].mean(),
        (angle[mid] / exact[mid]).mean(), axis_y.mean(), zs[0], zs[1], ys[0], ys[1]))
