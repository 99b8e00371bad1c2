#!/usr/bin/env python3
"""Writes scenes/depth_precision_1eN.json for N = 1..6: far/near = 10^N.

Each scene has six tiles at distances spread geometrically from the near to the far plane. A tile
is a back quad, turned 25 degrees about its vertical axis so that depth varies across it, and,
over its left part, a parallel front quad 1e-4 of the distance nearer: a depth format
whose step at that distance is coarser than the gap draws the back quad there (z-fighting; the
front quad has the higher id, so an exact tie shows the back one). A seventh pair of quads lies
in one plane (exactly coplanar): every format and the reference must give it to the lower id.
"""
import json
import math
import pathlib

RELATIVE_GAP = 1e-4
TILES = 6
WIDTH, HEIGHT = 384, 128
FOVY = 40.0
NEAR = 1.0


TILT = math.tan(math.radians(25))  # tiles turn about their vertical axis: depth varies across


def quad(cx, cy, z, hw, hh, tilt=0.0, pivot=None):
    """A quad in the plane depth = z + tilt * (x - pivot): parallel quads share tilt and pivot."""
    pivot = cx if pivot is None else pivot
    def depth(x):
        return z + tilt * (x - pivot)
    return [[cx - hw, cy - hh, depth(cx - hw)], [cx + hw, cy - hh, depth(cx + hw)],
            [cx + hw, cy + hh, depth(cx + hw)], [cx - hw, cy + hh, depth(cx - hw)]]


def r(v):
    return [[float(f"{c:.12g}") for c in p] for p in v]


def scene(exponent):
    far = NEAR * 10 ** exponent
    tan_y = math.tan(math.radians(FOVY / 2))
    tan_x = tan_y * WIDTH / HEIGHT
    polygons = []
    lo, hi = 1.5 * NEAR, 0.8 * far
    for k in range(TILES):
        s = lo * (hi / lo) ** (k / (TILES - 1))
        x_ndc = -1 + (2 * k + 1) / TILES
        cx, cy = x_ndc * tan_x * s, 0.3 * tan_y * s
        hw, hh = 0.13 * tan_x * s, 0.45 * tan_y * s
        polygons.append({"name": f"tile {k} back (s = {s:.4g})", "color": [0.25, 0.3, 0.8],
                         "vertices": r(quad(cx, cy, -s, hw, hh, TILT))})
        front = s * (1 - RELATIVE_GAP)
        polygons.append({"name": f"tile {k} front, {RELATIVE_GAP:g} nearer", "color": [0.95, 0.75, 0.2],
                         "vertices": r(quad(cx - 0.3 * hw, cy, -front, 0.6 * hw, 0.8 * hh, TILT, cx))})
    s = math.sqrt(lo * hi)
    hh = 0.18 * tan_y * s
    cy = -0.7 * tan_y * s
    polygons.append({"name": "coplanar A (lower id wins the overlap)", "color": [0.3, 0.8, 0.35],
                     "vertices": r(quad(-0.15 * tan_x * s, cy, -s, 0.25 * tan_x * s, hh))})
    polygons.append({"name": "coplanar B", "color": [0.85, 0.3, 0.3],
                     "vertices": r(quad(0.15 * tan_x * s, cy, -s, 0.25 * tan_x * s, hh))})
    return {
        "description": (f"Depth precision at far/near = 1e{exponent}: six tiles from near to far, each a "
                        f"quad with a second one {RELATIVE_GAP:g} of its distance in front of it "
                        "(yellow must show). Formats whose depth step is coarser than that gap "
                        "show blue instead. Below: two exactly coplanar quads; the lower id (green) "
                        "wins their overlap in every format."),
        "image": {"width": WIDTH, "height": HEIGHT},
        "camera": {"eye": [0, 0, 0], "target": [0, 0, -1], "fovy": FOVY, "near": NEAR, "far": far},
        "polygons": polygons,
    }


def main():
    out = pathlib.Path(__file__).resolve().parent.parent / "scenes"
    for exponent in range(1, 7):
        path = out / f"depth_precision_1e{exponent}.json"
        path.write_text(json.dumps(scene(exponent), indent=2) + "\n")
        print("wrote", path)


if __name__ == "__main__":
    main()
