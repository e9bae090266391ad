"""Writes a gear-like test part as an OFF surface: an extruded toothed profile.

    /usr/bin/python3 scripts/make-gear.py gear.off [teeth] [root_radius] [tip_radius] [height]

Each tooth is a trapezoid: its flanks meet the root circle and the tip at dihedral angles far
from 90 and 180 degrees (about 120 to 150), the case that sharp-feature rounding has to decide.
Caps are fanned from their centre point. Then: metricfields mesh gear.off -o gear.mesh
"""
import math
import sys

out = sys.argv[1]
teeth = int(sys.argv[2]) if len(sys.argv) > 2 else 12
r_root = float(sys.argv[3]) if len(sys.argv) > 3 else 0.8
r_tip = float(sys.argv[4]) if len(sys.argv) > 4 else 1.0
height = float(sys.argv[5]) if len(sys.argv) > 5 else 0.4

# Per tooth period: root arc (2 segments), rising flank, tip (1 segment), falling flank.
profile = []
period = 2 * math.pi / teeth
for k in range(teeth):
    a0 = k * period
    for f, r in ((0.0, r_root), (0.2, r_root), (0.4, r_root), (0.55, r_tip), (0.85, r_tip)):
        a = a0 + f * period
        profile.append((r * math.cos(a), r * math.sin(a)))
n = len(profile)
verts = [(x, y, 0.0) for x, y in profile] + [(x, y, height) for x, y in profile]
verts += [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
cb, ct = 2 * n, 2 * n + 1
faces = []
for i in range(n):
    j = (i + 1) % n
    faces.append((i, j, n + j))
    faces.append((i, n + j, n + i))
    faces.append((cb, j, i))
    faces.append((ct, n + i, n + j))
with open(out, "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
    for v in verts:
        f.write("%.17g %.17g %.17g\n" % v)
    for t in faces:
        f.write("3 %d %d %d\n" % t)
print("wrote", out, len(verts), "vertices", len(faces), "triangles")
