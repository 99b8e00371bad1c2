#!/usr/bin/env python3
"""Writes scenes/bench/city.json and scenes/meshes/sphere_960.obj: 1,024 spheres of 960
triangles each (983,040 triangles) on a 32 x 32 grid around the camera, for measuring what
frustum culling of whole objects saves at scale. The camera looks along one axis with a 60
degree field of view, so most spheres are behind it or to the side. Kept out of scenes/ itself
so that the tests, which run every algorithm on every scene there, do not run brute force on a
million triangles."""
import json
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "scenes"
STACKS, SLICES = 17, 30  # caps 2 * 30 + bands 2 * 30 * (17 - 2) = 960 triangles


def sphere_obj():
    lines = ["# UV sphere, radius 1, %d stacks x %d slices" % (STACKS, SLICES)]
    lines.append("v 0 1 0")
    for s in range(1, STACKS):
        phi = math.pi * s / STACKS
        for k in range(SLICES):
            theta = 2 * math.pi * k / SLICES
            lines.append("v %.6f %.6f %.6f" % (math.sin(phi) * math.cos(theta), math.cos(phi),
                                               math.sin(phi) * math.sin(theta)))
    lines.append("v 0 -1 0")
    top, bottom = 1, 2 + (STACKS - 1) * SLICES

    def ring(s, k):
        return 2 + (s - 1) * SLICES + k % SLICES

    faces = 0
    for k in range(SLICES):
        lines.append("f %d %d %d" % (top, ring(1, k + 1), ring(1, k)))
        faces += 1
    for s in range(1, STACKS - 1):
        for k in range(SLICES):
            a, b, c, d = ring(s, k), ring(s, k + 1), ring(s + 1, k + 1), ring(s + 1, k)
            lines.append("f %d %d %d" % (a, b, c))
            lines.append("f %d %d %d" % (a, c, d))
            faces += 2
    for k in range(SLICES):
        lines.append("f %d %d %d" % (bottom, ring(STACKS - 1, k), ring(STACKS - 1, k + 1)))
        faces += 1
    assert faces == 960
    (ROOT / "meshes" / "sphere_960.obj").write_text("\n".join(lines) + "\n")


def city():
    meshes = []
    n, spacing = 32, 6.0
    for i in range(n):
        for j in range(n):
            x, z = (i - n / 2 + 0.5) * spacing, (j - n / 2 + 0.5) * spacing
            meshes.append({"obj": "../meshes/sphere_960.obj",
                           "color": [0.3 + 0.6 * i / n, 0.4, 0.3 + 0.6 * j / n],
                           "transform": {"scale": 1.5 + (i * 7 + j * 3) % 5 * 0.2, "translate": [x, 1.5, z]}})
    scene = {
        "description": "1,024 spheres (983,040 triangles) around the camera: frustum culling of "
                       "whole objects at scale.",
        "image": {"width": 1024, "height": 768},
        "camera": {"eye": [0, 4, 0], "target": [0, 2, -40], "fovy": 60, "near": 0.5, "far": 150},
        "meshes": meshes,
    }
    (ROOT / "bench" / "city.json").write_text(json.dumps(scene, indent=1) + "\n")


if __name__ == "__main__":
    sphere_obj()
    city()
