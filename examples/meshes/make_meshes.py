#!/usr/bin/env python3
"""Writes the example meshes (OFF, metres, z up) used by ../mesh_mould_3d.json.

beam_mould.off  the walls of an open-topped beam mould as one closed solid: cavity
                x 0..0.2, y 0..0.1, z 0..0.2, walls T thick (bottom and four sides).
duct_former.off a 90 mm cylinder along y through the cavity's centre (x = 0.1, z = 0.1),
                reaching T/2 into both end walls, so the scene's union of the two (CGAL
                corefinement) is one solid.
Run it again after changing the numbers below; the scene file names the results.
"""
import math

W, L, H, T = 0.2, 0.1, 0.2, 0.06
R, SEGMENTS = 0.045, 96


def write_off(path, vertices, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for v in vertices:
            f.write("%.9g %.9g %.9g\n" % v)
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(str(i) for i in face)))


def oriented(vertices, face, outward):
    """The face with its corners in the order whose normal points along `outward`."""
    a, b, c = (vertices[i] for i in face[:3])
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    return face if sum(n[k] * outward[k] for k in range(3)) > 0 else face[::-1]


def beam_mould():
    xs, ys = (-T, W + T), (-T, L + T)
    v = []
    def corners(x0, x1, y0, y1, z):
        start = len(v)
        v.extend([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)])
        return list(range(start, start + 4))
    ob = corners(xs[0], xs[1], ys[0], ys[1], -T)  # outer bottom
    ot = corners(xs[0], xs[1], ys[0], ys[1], H)   # outer top (rim, outside edge)
    it = corners(0.0, W, 0.0, L, H)               # rim, inside edge
    ib = corners(0.0, W, 0.0, L, 0.0)             # cavity floor
    sides = [(0, 1, (0, -1, 0)), (1, 2, (1, 0, 0)), (2, 3, (0, 1, 0)), (3, 0, (-1, 0, 0))]
    faces = [oriented(v, ob, (0, 0, -1)), oriented(v, ib, (0, 0, 1))]
    for i, j, n in sides:
        faces.append(oriented(v, [ob[i], ob[j], ot[j], ot[i]], n))                   # outside
        faces.append(oriented(v, [ot[i], ot[j], it[j], it[i]], (0, 0, 1)))           # rim
        faces.append(oriented(v, [it[i], it[j], ib[j], ib[i]], tuple(-c for c in n)))  # cavity wall
    write_off("beam_mould.off", v, faces)


def duct_former():
    y0, y1 = -T / 2, L + T / 2
    v = []
    for y in (y0, y1):
        for k in range(SEGMENTS):
            a = 2 * math.pi * k / SEGMENTS
            v.append((W / 2 + R * math.cos(a), y, H / 2 + R * math.sin(a)))
    faces = []
    for k in range(SEGMENTS):
        m = (k + 1) % SEGMENTS
        a = 2 * math.pi * (k + 0.5) / SEGMENTS
        faces.append(oriented(v, [k, m, SEGMENTS + m, SEGMENTS + k], (math.cos(a), 0, math.sin(a))))
    faces.append(oriented(v, list(range(SEGMENTS)), (0, -1, 0)))
    faces.append(oriented(v, list(range(SEGMENTS, 2 * SEGMENTS)), (0, 1, 0)))
    write_off("duct_former.off", v, faces)


if __name__ == "__main__":
    beam_mould()
    duct_former()
