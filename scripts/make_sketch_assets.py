#!/usr/bin/env python3
"""Writes the curve networks of assets/sketch/ (issue 8's gallery): strokes as a pen draws them
(a point every millimetre), with tremor and missed ends where the network is meant to test them.
Run from the repository root: python3 scripts/make_sketch_assets.py"""
import json
import math
import random


def drawn(points, wobble=0.0, noise=0.0, seed=1):
    rng = random.Random(seed)
    p1, p2, p3 = (rng.uniform(0, 6.283) for _ in range(3))
    out = []
    for i, (x, y, z) in enumerate(points):
        t = i * 0.15
        out.append([round(x + wobble * math.sin(t + p1) + rng.gauss(0, noise), 3),
                    round(y + wobble * math.sin(1.3 * t + p2) + rng.gauss(0, noise), 3),
                    round(z + wobble * math.sin(0.7 * t + p3) + rng.gauss(0, noise), 3)])
    return out


def line(a, b, miss=(0.0, 0.0)):
    d = [b[k] - a[k] for k in range(3)]
    length = math.sqrt(sum(c * c for c in d))
    u = [c / length for c in d]
    a = [a[k] - u[k] * miss[0] for k in range(3)]
    b = [b[k] + u[k] * miss[1] for k in range(3)]
    n = max(2, int(length))
    return [[a[k] + (b[k] - a[k]) * i / n for k in range(3)] for i in range(n + 1)]


def box_edges(lo, hi):
    corners = [[hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]] for i in range(8)]
    return [(corners[a], corners[a | bit]) for a in range(8) for bit in (1, 2, 4) if not a & bit]


def strokes_of(segments, sharp, wobble=0.0, noise=0.0, miss=0.0, seed=1):
    rng = random.Random(seed)
    out = []
    for i, (a, b) in enumerate(segments):
        m = (rng.uniform(-miss, miss), rng.uniform(-miss, miss))
        out.append({"points": drawn(line(a, b, m), wobble, noise, seed + i), "sharp": sharp})
    return out


def ring_arc(centre, radius, a0, a1, up=1):
    """An arc in the horizontal plane y = centre[1] (y is up), angles about +y from +x towards -z."""
    n = max(8, int(abs(a1 - a0) * radius))
    return [[centre[0] + radius * math.cos(a0 + (a1 - a0) * i / n), centre[1],
             centre[2] - radius * math.sin(a0 + (a1 - a0) * i / n)] for i in range(n + 1)]


def profile(direction, heights_radii):
    """A vertical profile through (radius, height) pairs at an angle, a Catmull-Rom of 1 mm steps."""
    c, s = math.cos(direction), math.sin(direction)
    pts = []
    hr = heights_radii
    for k in range(len(hr) - 1):
        h0, r0 = hr[k]
        h1, r1 = hr[k + 1]
        hm, rm = hr[max(k - 1, 0)]
        hp, rp = hr[min(k + 2, len(hr) - 1)]
        n = max(4, int(abs(h1 - h0)))
        for i in range(n):
            t = i / n
            def cr(p0, p1, p2, p3):
                return 0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t ** 3)
            h = cr(hm, h0, h1, hp)
            r = cr(rm, r0, r1, rp)
            pts.append([r * c, h, -r * s])
    h, r = hr[-1]
    pts.append([r * c, h, -r * s])
    return pts


def write(name, doc):
    with open("assets/sketch/" + name, "w") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")


def truncated_cube():
    """A 100 mm cube with the two corners of its top back edge cut 30 mm deep: two hexagons, two
    pentagons, two quads and two triangles."""
    s, cut = 100.0, 30.0
    A, B = (s, s, s), (0.0, s, s)
    a = {"x": (s - cut, s, s), "y": (s, s - cut, s), "z": (s, s, s - cut)}
    b = {"x": (cut, s, s), "y": (0.0, s - cut, s), "z": (0.0, s, s - cut)}
    edges = []
    for p, q in box_edges((0, 0, 0), (s, s, s)):
        p, q = list(p), list(q)
        for corner, cuts in ((A, a), (B, b)):
            for end in (0, 1):
                e = (p, q)[end]
                if tuple(e) == corner:
                    other = (q, p)[end]
                    axis = [k for k in range(3) if e[k] != other[k]][0]
                    new = list(cuts["xyz"[axis]])
                    if end == 0:
                        p = new
                    else:
                        q = new
        edges.append((p, q))
    for cuts in (a, b):
        edges += [(cuts["x"], cuts["y"]), (cuts["y"], cuts["z"]), (cuts["z"], cuts["x"])]
    return edges


def l_block():
    """An L-shaped block 30 mm high: its top and bottom are hexagons with a reflex corner, the
    inner vertical edge is concave."""
    outline = [(0.0, 0.0), (80.0, 0.0), (80.0, 20.0), (20.0, 20.0), (20.0, 80.0), (0.0, 80.0)]
    edges = []
    for i, (x, z) in enumerate(outline):
        nx, nz = outline[(i + 1) % len(outline)]
        edges += [((x, 0.0, z), (nx, 0.0, nz)), ((x, 30.0, z), (nx, 30.0, nz)), ((x, 0.0, z), (x, 30.0, z))]
    return edges


def vase(wobble=0.0, noise=0.0):
    """Half of a vase on x >= 0 (y up), mirrored by the symmetry plane x = 0: four half rings, the
    profile at +x and the two in the plane. Open at the top."""
    rings = [(0.0, 30.0), (40.0, 45.0), (90.0, 25.0), (120.0, 35.0)]
    strokes = []
    for i, (h, r) in enumerate(rings):
        strokes.append({"points": drawn(ring_arc((0, h, 0), r, -math.pi / 2 - 0.02, math.pi / 2 + 0.02), wobble, noise, 10 + i)})
    for i, angle in enumerate((0.0, math.pi / 2, -math.pi / 2)):
        strokes.append({"points": drawn(profile(angle, [(h, r) for h, r in rings]), wobble, noise, 20 + i)})
    return {"symmetry": {"point": [0, 0, 0], "normal": [1, 0, 0]}, "strokes": strokes, "holes": [{"near": [0, 120, 0]}]}


def loop_on(centre, across, up, radius):
    """A closed stroke: a circle about centre in the plane of the unit vectors across and up."""
    n = max(16, int(2 * math.pi * radius))
    return [[round(centre[k] + radius * (math.cos(2 * math.pi * i / n) * across[k] + math.sin(2 * math.pi * i / n) * up[k]), 3)
             for k in range(3)] for i in range(n + 1)]


def vase_radius(h):
    pts = profile(0.0, [(0.0, 30.0), (40.0, 45.0), (90.0, 25.0), (120.0, 35.0)])
    return min(pts, key=lambda p: abs(p[1] - h))[0]


def vase_with_handle():
    """The vase, two holes cut on its side at 45 degrees (one in the lower band, one in the middle
    one) and a handle skinned between them along a drawn guide."""
    doc = vase()
    theta = math.pi / 4
    radial, across = (math.cos(theta), 0.0, -math.sin(theta)), (-math.sin(theta), 0.0, -math.cos(theta))
    ends = []
    for h in (25.0, 70.0):
        r = vase_radius(h)
        centre = [r * radial[0], h, r * radial[2]]
        ends.append(centre)
        doc.setdefault("hole_loops", []).append({"points": loop_on(centre, across, (0, 1, 0), 7.0)})
    guide = []
    for i in range(41):
        t = i / 40
        s = (1 - math.cos(math.pi * t)) / 2  # leaves and meets the vase along its normal
        guide.append([round((1 - s) * ends[0][k] + s * ends[1][k] + math.sin(math.pi * t) * 35.0 * radial[k], 3) for k in range(3)])
    doc["skins"] = [{"from": ends[0], "to": ends[1], "guide": guide}]
    return doc


def submarine():
    """Figure 2.20's submarine from a box and a cylinder: a rounded box for the hull, a hole cut in
    its top and a tower skinned from it up to a drawn ring that keeps its cap."""
    strokes = strokes_of(box_edges((-100, 0, -30), (100, 50, 30)), False, 0.2, 0.05, 2.0, 3)
    ring = loop_on((20.0, 85.0, 0.0), (1, 0, 0), (0, 0, 1), 12.0)
    strokes.append({"points": ring})
    return {"strokes": strokes, "hole_loops": [{"points": loop_on((20.0, 58.0, 0.0), (1, 0, 0), (0, 0, 1), 12.0)}],
            "skins": [{"from": [20, 58, 0], "to": [20, 85, 0]}]}


def main():
    write("box-sharp.json", {"strokes": strokes_of(box_edges((0, 0, 0), (100, 80, 60)), True, 0.2, 0.05, 3.0, 1)})
    write("box-round.json", {"strokes": strokes_of(box_edges((0, 0, 0), (100, 80, 60)), False, 0.2, 0.05, 3.0, 1)})
    # A trembling hand: 1 mm of wobble and 0.3 mm of noise, ends up to 5 mm off; fitted within 1.5 mm.
    write("box-tremor.json", {"fit_tolerance_mm": 1.5,
                              "strokes": strokes_of(box_edges((0, 0, 0), (100, 80, 60)), True, 1.0, 0.3, 5.0, 5)})
    write("truncated-cube.json", {"strokes": strokes_of(truncated_cube(), True)})
    write("l-block.json", {"strokes": strokes_of(l_block(), True, 0.2, 0.05, 2.0, 7)})
    write("vase-symmetry.json", vase())
    write("vase-handle.json", vase_with_handle())
    write("submarine.json", submarine())


if __name__ == "__main__":
    main()
