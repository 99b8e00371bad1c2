#!/usr/bin/env python3
"""Writes scenes/mesh_no_cracks.json and scenes/slivers.json (seeded, reproducible)."""
import json
import math
import pathlib
import random

OUT = pathlib.Path(__file__).resolve().parent.parent / "scenes"


def mesh_no_cracks():
    """A jittered, T-junction-free terrain mesh seen from straight above: its projection tiles
    the outline rectangle, so every sample inside is covered exactly once."""
    rng = random.Random(7)
    nx, nz, x0, x1, z0, z1 = 12, 9, -3.0, 3.0, -2.0, 2.0
    verts = []
    for j in range(nz + 1):
        for i in range(nx + 1):
            x = x0 + (x1 - x0) * i / nx
            z = z0 + (z1 - z0) * j / nz
            if 0 < i < nx:
                x += rng.uniform(-0.2, 0.2) * (x1 - x0) / nx
            if 0 < j < nz:
                z += rng.uniform(-0.2, 0.2) * (z1 - z0) / nz
            y = 0.3 * math.sin(1.3 * x) * math.cos(1.7 * z) + rng.uniform(-0.05, 0.05)
            verts.append([round(x, 6), round(y, 6), round(z, 6)])
    faces = []
    for j in range(nz):
        for i in range(nx):
            a = j * (nx + 1) + i
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            # Counter-clockwise seen from above (+y), alternating diagonals.
            faces += [[a, d, c], [a, c, b]] if (i + j) % 2 == 0 else [[a, d, b], [b, d, c]]
    return {
        "description": "A jittered terrain mesh, 216 triangles sharing exact vertices (no "
                       "T-junctions), seen from straight above. Its triangles tile the outline "
                       "rectangle: every sample inside is covered exactly once (no cracks, no pixel "
                       "drawn twice), which only a shared, exact fill rule guarantees.",
        "image": {"width": 240, "height": 160},
        "camera": {"projection": "orthographic", "height": 4.4, "eye": [0, 10, 0],
                   "target": [0, 0, 0], "up": [0, 0, -1], "near": 1, "far": 20},
        "meshes": [{"name": "terrain", "vertices": verts, "faces": faces}],
    }


def slivers():
    """Sixty-four slivers fanned from one point through a 20-degree wedge, and needles thinner
    than a pixel crossing a quad."""
    apex = (-2.8, -1.2)
    polys = []
    n = 64
    r = 6.0
    a0, a1 = math.radians(5), math.radians(25)
    ring = [(apex[0] + r * math.cos(a0 + (a1 - a0) * k / n), apex[1] + r * math.sin(a0 + (a1 - a0) * k / n))
            for k in range(n + 1)]
    for k in range(n):
        polys.append({"vertices": [[apex[0], apex[1], 0], [round(ring[k][0], 9), round(ring[k][1], 9), 0],
                                   [round(ring[k + 1][0], 9), round(ring[k + 1][1], 9), 0]]})
    polys.append({"name": "backdrop", "color": [0.3, 0.3, 0.35],
                  "vertices": [[-1, -1.5, -1], [3, -1.5, -1], [3, 1.5, -1], [-1, 1.5, -1]]})
    for k in range(6):
        x = -0.5 + 0.6 * k
        w = 0.002 * (k + 1)  # from a tenth of a pixel to more than half a pixel wide
        polys.append({"name": f"needle {k}", "color": [0.95, 0.9, 0.3],
                      "vertices": [[x - w, -1.4, -0.5], [x + w, -1.4, -0.5], [x + 0.3, 1.4, -0.2]]})
    return {
        "description": "Slivers: 64 thin triangles fanned from one vertex (their union must be the "
                       "wedge, with no crack and no sample covered twice) and needles from a tenth "
                       "of a pixel to half a pixel wide, which cover only the samples they contain.",
        "image": {"width": 320, "height": 200},
        "camera": {"projection": "orthographic", "height": 3.6, "eye": [0.2, 0, 5], "target": [0.2, 0, 0],
                   "near": 1, "far": 20},
        "polygons": polys,
    }


def main():
    for name, scene in [("mesh_no_cracks", mesh_no_cracks()), ("slivers", slivers())]:
        path = OUT / f"{name}.json"
        path.write_text(json.dumps(scene, indent=2) + "\n")
        print("wrote", path)


if __name__ == "__main__":
    main()
