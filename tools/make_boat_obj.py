#!/usr/bin/env python3
"""Writes assets/meshes/boat.obj: a small rowing boat made for this repository
(ours, not downloaded), to show and test OBJ loading. It is built the way an
OBJ from a modelling program often is: a hull of quads lofted through
cross-sections, a deck and a transom that are single polygons of many
corners (triangulated on loading), a cabin of quads, uvs (vt) and no
normals (vn), so the program makes smooth normals. The deck and the cabin
have positions of their own, so their edges stay sharp.

    python3 tools/make_boat_obj.py > assets/meshes/boat.obj
"""
import math

STATIONS = 9      # cross-sections from the stern (x = -1) to the bow (x = 1)
SECTION = 7       # points on each section, port gunwale - keel - starboard gunwale
GUNWALE = 0.15    # height of the hull's top edge
positions, uvs, faces = [], [], []


def half_width(x):
    return 0.05 + 0.33 * (1.0 - ((x + 0.2) / 1.2) ** 2) ** 0.6 if x > -0.2 else 0.38 - 0.1 * (-0.2 - x) / 0.8


def depth(x):
    return 0.12 + 0.18 * (1.0 - x * x) ** 0.5


def add(p, uv):
    positions.append(p)
    uvs.append(uv)
    return len(positions)


def face(corners, centre):
    """corners: OBJ indices; flipped if needed so that the face is
    counter-clockwise seen from outside (away from `centre`)."""
    p = [positions[i - 1] for i in corners]
    n = [0.0, 0.0, 0.0]
    for a, b in zip(p, p[1:] + p[:1]):  # Newell's normal
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    mid = [sum(c[k] for c in p) / len(p) for k in range(3)]
    if sum(n[k] * (mid[k] - centre[k]) for k in range(3)) < 0:
        corners = corners[::-1]
    faces.append(corners)


def section_point(x, j):
    t = math.pi * (j / (SECTION - 1) - 0.5)  # -pi/2 (port) .. pi/2 (starboard)
    return (x, GUNWALE - (depth(x) + GUNWALE) * math.cos(t), half_width(x) * math.sin(t))


xs = [-1.0 + 2.0 * i / (STATIONS - 1) for i in range(STATIONS)]
hull = [[add(section_point(x, j), ((x + 1) / 2, j / (SECTION - 1))) for j in range(SECTION)] for x in xs]
for i in range(STATIONS - 1):
    for j in range(SECTION - 1):
        face([hull[i][j], hull[i + 1][j], hull[i + 1][j + 1], hull[i][j + 1]], ((xs[i] + xs[i + 1]) / 2, 0.0, 0.0))

# The deck: one polygon of 2 * STATIONS corners along both gunwales.
port = [section_point(x, 0) for x in xs]
starboard = [section_point(x, SECTION - 1) for x in xs]
rim = port + starboard[::-1]
deck = [add(p, ((p[0] + 1) / 2, p[2] + 0.5)) for p in rim]
face(deck, (0.0, -1.0, 0.0))

# The transom: the stern's section as one polygon.
stern = [add(p, (0.5 + p[2], 0.5 + p[1])) for p in (section_point(-1.0, j) for j in range(SECTION))]
face(stern, (0.0, 0.0, 0.0))

# A cabin: a box of quads on the deck.
lo, hi = (-0.45, GUNWALE, -0.18), (0.15, GUNWALE + 0.22, 0.18)
centre = tuple((a + b) / 2 for a, b in zip(lo, hi))
for axis in range(3):
    for side in (0, 1):
        u_axis, v_axis = [k for k in range(3) if k != axis]
        corners = []
        for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = [0.0, 0.0, 0.0]
            p[axis] = (lo, hi)[side][axis]
            p[u_axis] = (lo, hi)[a][u_axis]
            p[v_axis] = (lo, hi)[b][v_axis]
            corners.append(add(tuple(p), (float(a), float(b))))
        face(corners, centre)

print("# A small boat, made for ProgrammableShading by tools/make_boat_obj.py (ours: no")
print("# third-party data). Quads, a deck of %d corners, uvs, no normals." % len(deck))
print("o boat")
for p in positions:
    print("v %.5f %.5f %.5f" % p)
for uv in uvs:
    print("vt %.5f %.5f" % uv)
for f in faces:
    print("f " + " ".join("%d/%d" % (i, i) for i in f))
