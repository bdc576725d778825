#!/usr/bin/env python3
"""Writes the sample models of the default scene (millimetres, resting on y = 0, outward faces).
Run from this folder; the outputs are committed, this script documents how they were made."""
import math


def write_obj(path, comment, vertices, faces):
    with open(path, "w") as f:
        f.write(f"# {comment}\n")
        for v in vertices:
            f.write("v %.6f %.6f %.6f\n" % v)
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def write_off(path, vertices, faces):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(vertices)} {len(faces)} 0\n")
        for v in vertices:
            f.write("%.6f %.6f %.6f\n" % v)
        for face in faces:
            f.write(f"{len(face)} " + " ".join(map(str, face)) + "\n")


def cube(size=60.0):
    h = size / 2
    v = [(x, y, z) for x in (-h, h) for y in (0.0, size) for z in (-h, h)]
    idx = lambda x, y, z: x * 4 + y * 2 + z
    faces = [
        [idx(0, 0, 0), idx(0, 0, 1), idx(0, 1, 1), idx(0, 1, 0)],  # -x
        [idx(1, 0, 0), idx(1, 1, 0), idx(1, 1, 1), idx(1, 0, 1)],  # +x
        [idx(0, 0, 0), idx(1, 0, 0), idx(1, 0, 1), idx(0, 0, 1)],  # -y
        [idx(0, 1, 0), idx(0, 1, 1), idx(1, 1, 1), idx(1, 1, 0)],  # +y
        [idx(0, 0, 0), idx(0, 1, 0), idx(1, 1, 0), idx(1, 0, 0)],  # -z
        [idx(0, 0, 1), idx(1, 0, 1), idx(1, 1, 1), idx(0, 1, 1)],  # +z
    ]
    return v, faces


def prism(side=70.0, depth=60.0):
    h = side * math.sqrt(3) / 2
    tri = [(-side / 2, 0.0), (side / 2, 0.0), (0.0, h)]
    v = [(x, y, -depth / 2) for x, y in tri] + [(x, y, depth / 2) for x, y in tri]
    faces = [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [2, 0, 3, 5]]
    return v, faces


def vase(segments=16):
    # (radius, height) profile from the foot to the lip; quads around, n-gon caps at both ends.
    profile = [(28, 0), (34, 8), (38, 22), (36, 40), (26, 58), (18, 70), (20, 80), (24, 86)]
    v = []
    for r, y in profile:
        for s in range(segments):
            a = 2 * math.pi * s / segments
            v.append((r * math.cos(a), float(y), -r * math.sin(a)))
    faces = []
    for ring in range(len(profile) - 1):
        for s in range(segments):
            a, b = ring * segments + s, ring * segments + (s + 1) % segments
            faces.append([a, b, b + segments, a + segments])
    faces.append(list(range(segments))[::-1])  # bottom, facing down
    top = (len(profile) - 1) * segments
    faces.append([top + s for s in range(segments)])
    return v, faces


def torus(major=45.0, minor=14.0, nu=32, nv=12):
    v = []
    for i in range(nu):
        a = 2 * math.pi * i / nu
        for j in range(nv):
            b = 2 * math.pi * j / nv
            r = major + minor * math.cos(b)
            v.append((r * math.cos(a), minor + minor * math.sin(b), -r * math.sin(a)))
    faces = []
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            faces.append([a, b, c, d])
    return v, faces


def ball(radius=50.0, n=16):
    """A quad ball: a cube's faces cut into n x n quads, pushed onto the sphere, resting on y = 0.
    Dense enough (edges about 5 mm) for the local tools: selections, cuts, sculpting."""
    index = {}
    v = []

    def vertex(p):
        key = tuple(round(c, 9) for c in p)
        if key not in index:
            length = math.sqrt(sum(c * c for c in p))
            index[key] = len(v)
            v.append(tuple(radius * c / length + (radius if k == 1 else 0.0) for k, c in enumerate(p)))
        return index[key]

    faces = []
    # Each cube face: its normal axis, sign and two in-plane axes ordered so the quads face outwards.
    for axis in range(3):
        for sign in (-1.0, 1.0):
            u_axis, w_axis = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                u_axis, w_axis = w_axis, u_axis
            for i in range(n):
                for j in range(n):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = sign
                        p[u_axis] = -1 + 2 * (i + di) / n
                        p[w_axis] = -1 + 2 * (j + dj) / n
                        quad.append(vertex(p))
                    faces.append(quad)
    return v, faces


if __name__ == "__main__":
    write_obj("cube.obj", "airclay sample: 60 mm cube, 6 quads", *cube())
    write_off("prism.off", *prism())
    write_obj("vase.obj", "airclay sample: lathed vase, quads and 16-gon caps", *vase())
    write_obj("torus.obj", "airclay sample: quad torus", *torus())
    write_obj("ball.obj", "airclay sample: quad ball, 50 mm radius, 1536 quads", *ball())
