#!/usr/bin/env python3
"""Picture of a frame field slice for the notes (no rendering stack needed: numpy + zlib PNG).

    /usr/bin/python3 scripts/plot-frame-slice.py FRAMES.vti SING.vtp OUT.png [--axis y] [--scale 8] [--depth]

Colour: the frames' turn about the slice normal, 4*theta as hue (the octahedral symmetry makes
theta and theta + 90 degrees the same frame, so one hue cycle is a quarter turn). Dots: the
singular curves crossing the slice's middle plane, white = valence 3, black = valence 5,
grey = other types. Made for the thesis's layered metrics, whose frames keep one axis along y.
With --depth (the frames.vti of `run --adaptive`): colour by the octree leaf depth of the Depth
array instead, light (coarse) to dark blue (fine).
"""
import struct
import sys
import zlib

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader


def read(reader, path):
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def png(path, rgb):
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].astype(np.uint8).tobytes() for y in range(h))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def hsv(h):
    h = (h % 1.0) * 6
    i = np.floor(h).astype(int) % 6
    f = h - np.floor(h)
    q, t = 1 - f, f
    table = [(1, t, 0), (q, 1, 0), (0, 1, t), (0, q, 1), (t, 0, 1), (1, 0, q)]
    out = np.zeros(h.shape + (3,))
    for k, (r, g, b) in enumerate(table):
        m = i == k
        out[m, 0] = r if np.isscalar(r) else r[m]
        out[m, 1] = g if np.isscalar(g) else g[m]
        out[m, 2] = b if np.isscalar(b) else b[m]
    return 55 + 200 * out


def main():
    args = sys.argv[1:]
    scale = 8
    if "--scale" in args:
        i = args.index("--scale")
        scale = int(args[i + 1])
        del args[i:i + 2]
    by_depth = "--depth" in args
    if by_depth:
        args.remove("--depth")
    frames_path, sing_path, out_path = args[:3]
    img = read(vtkXMLImageDataReader(), frames_path)
    nx, ny, nz = img.GetDimensions()
    R = vtk_to_numpy(img.GetPointData().GetArray("Rotation")).reshape(nz, ny, nx, 3, 3)
    j = ny // 2
    Rs = R[:, j]  # (z, x, 3, 3), columns are the frame axes
    # The axis closest to y is the slice normal; the turn of another axis about y in the xz plane.
    ycomp = np.abs(Rs[..., 1, :])
    normal = ycomp.argmax(-1)
    other = (normal + 1) % 3
    ax = np.take_along_axis(Rs[..., 0, :], other[..., None], -1)[..., 0]
    az = np.take_along_axis(Rs[..., 2, :], other[..., None], -1)[..., 0]
    theta = np.arctan2(az, ax)
    rgb = hsv(4 * theta / (2 * np.pi))[::-1]  # z up
    if by_depth:
        depth = vtk_to_numpy(img.GetPointData().GetArray("Depth")).reshape(nz, ny, nx)[:, j].astype(float)
        t = (depth - depth.min()) / max(1.0, depth.max() - depth.min())
        light, dark = np.array([235.0, 240, 250]), np.array([40.0, 70, 160])
        rgb = (light + t[..., None] * (dark - light))[::-1]
    rgb = np.kron(rgb, np.ones((scale, scale, 1)))
    # Singular curves: their points on the middle corner plane y ~ 0.5.
    sing = read(vtkXMLPolyDataReader(), sing_path)
    origin, spacing = img.GetOrigin(), img.GetSpacing()
    typ = vtk_to_numpy(sing.GetCellData().GetArray("Type"))
    for c in range(sing.GetNumberOfCells()):
        ids = sing.GetCell(c).GetPointIds()
        colour = {1: 255, 2: 0}.get(int(typ[c]), 128)
        for k in range(ids.GetNumberOfIds()):
            x, y, z = sing.GetPoint(ids.GetId(k))
            if abs(y - (origin[1] + (j - 0.5) * spacing[1])) > 0.5 * spacing[1] + 1e-9:
                continue
            u = int(round(((x - origin[0]) / spacing[0] + 0.5) * scale))
            v = int(round((nz - ((z - origin[2]) / spacing[2] + 0.5)) * scale))
            r = max(2, scale // 2)
            rgb[max(0, v - r):v + r, max(0, u - r):u + r] = colour
    png(out_path, rgb)


if __name__ == "__main__":
    main()
