#!/usr/bin/env python3
"""Writes hopper.stl: a square pyramidal hopper (an open shell) for scenes/examples/hopper_mesh.yaml.

Units are millimetres (the scene reads it with scale: 0.001). The outlet is 60 mm square at z = 80 mm,
the inlet 160 mm square at z = 200 mm; each of the four sloping faces is split into a 5 x 5 grid of
quads (two triangles each), so the contact search meets edges, vertices and the creases where the faces
meet. Corner and edge points are computed the same way on both faces that share them, so they weld.
Run: python3 make_hopper.py  (writes hopper.stl next to this script; binary STL, 200 triangles).
"""
import os
import struct

OUTLET, INLET = 60.0, 160.0      # mm, side of the square openings
Z_OUTLET, Z_INLET = 80.0, 200.0  # mm
N = 5                            # quads per face side


def lerp(a, b, t):
    return tuple((1.0 - t) * x + t * y for x, y in zip(a, b))


def corners(side, z):
    h = side / 2.0
    return [(-h, -h, z), (h, -h, z), (h, h, z), (-h, h, z)]  # counter-clockwise seen from +z


def triangles():
    bottom, top = corners(OUTLET, Z_OUTLET), corners(INLET, Z_INLET)
    for f in range(4):
        b0, b1, t0, t1 = bottom[f], bottom[(f + 1) % 4], top[f], top[(f + 1) % 4]
        def point(i, j):
            # along the face (i) at height j: edge points first, so shared edges match bit for bit
            return lerp(lerp(b0, t0, j / N), lerp(b1, t1, j / N), i / N)
        for i in range(N):
            for j in range(N):
                p00, p10, p01, p11 = point(i, j), point(i + 1, j), point(i, j + 1), point(i + 1, j + 1)
                # normals point into the hopper (towards the axis), the side the soil is on
                yield (p00, p01, p10)
                yield (p10, p01, p11)


def normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def main():
    tris = list(triangles())
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hopper.stl")
    with open(path, "wb") as out:
        out.write(b"rollsim example: square hopper, mm".ljust(80, b" "))
        out.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            out.write(struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0))
    print(f"{path}: {len(tris)} triangles")


if __name__ == "__main__":
    main()
