#!/usr/bin/env python3
"""Writes the shipped texture scenes (scenes/texture_*.json)."""
import json
import math
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "scenes"
# A floor y = 0 from just behind the camera to far away; uv = world / kRepeat.
HALF_W, NEAR_Z, FAR_Z, REPEAT = 400.0, 4.0, -800.0, 8.0


def floor(texture, filter_name=None):
    xs, zs = (-HALF_W, HALF_W), (NEAR_Z, FAR_Z)
    verts = [[xs[0], 0, zs[0]], [xs[1], 0, zs[0]], [xs[1], 0, zs[1]], [xs[0], 0, zs[1]]]
    poly = {"name": "floor", "vertices": verts,
            "uvs": [[v[0] / REPEAT, -v[2] / REPEAT] for v in verts], "texture": texture}
    if filter_name:
        poly["filter"] = filter_name
    return poly


def camera(roll_deg=0.0):
    r = math.radians(roll_deg)
    return {"eye": [0, 1.5, 4], "target": [0, 0.4, -20], "up": [math.sin(r), math.cos(r), 0],
            "fovy": 60, "near": 0.1, "far": 2000}


def scene(description, textures, polygons, cam):
    return {"description": description, "image": {"width": 320, "height": 240, "background": [0.6, 0.7, 0.9]},
            "camera": cam, "textures": textures, "polygons": polygons}


CHECKER = {"name": "checker", "procedural": "checker", "size": [256, 256], "cells": 8, "wrap": "repeat"}


def write(name, doc):
    (OUT / name).write_text(json.dumps(doc, indent=1) + "\n")


write("texture_checker_horizon.json", scene(
    "Checkerboard floor to the horizon: minification grows without bound towards the top.",
    [CHECKER], [floor("checker")], camera()))
for roll in (22.5, 45):
    write(f"texture_checker_roll{int(roll * 10) if roll % 1 else int(roll)}.json", scene(
        f"The checkerboard floor with the camera rolled {roll} degrees: footprints no longer line up "
        "with the texture axes, so ripmap and sat blur like trilinear.",
        [CHECKER], [floor("checker")], camera(roll)))
write("texture_mip_levels.json", scene(
    "Colour-coded mip levels on the floor: each level has its own colour, so the image shows "
    "which level every pixel reads (red 0, green 1, blue 2, yellow 3, ...).",
    [{"name": "levels", "procedural": "mip_levels", "size": [256, 256], "wrap": "repeat"}],
    [floor("levels", "trilinear")], camera()))
write("texture_zone_plate.json", scene(
    "A zone plate on a slightly tilted square: its frequency rises to the texel Nyquist limit at "
    "the rim, so any aliasing shows as false rings.",
    [{"name": "zone", "procedural": "zone_plate", "size": [512, 512], "wrap": "clamp_to_edge"}],
    [{"name": "plate", "vertices": [[-2, -1.5, 0], [2, -1.5, -1], [2, 1.5, -1], [-2, 1.5, 0]],
      "uvs": [[0, 1], [1, 1], [1, 0], [0, 0]], "texture": "zone"}],
    {"eye": [0, 0, 3.2], "target": [0, 0, 0], "fovy": 60}))
write("texture_text_page.json", scene(
    "Pseudo-text on a page tilted away from the viewer: thin strokes, strongly anisotropic at the top.",
    [{"name": "text", "procedural": "text", "size": [1024, 1024], "cells": 40, "wrap": "clamp_to_border",
      "border": [1, 1, 1], "color_a": [0.02, 0.02, 0.02], "color_b": [0.95, 0.93, 0.85]}],
    [{"name": "page", "vertices": [[-1.5, 0, 1], [1.5, 0, 1], [1.5, 0, -5], [-1.5, 0, -5]],
      "uvs": [[0, 1], [1, 1], [1, 0], [0, 0]], "texture": "text"}],
    {"eye": [0, 0.8, 2.2], "target": [0, 0, -1], "fovy": 55}))

# The bench's scale section (`workbench bench --family texture --scale`): the horizon floor with a
# 2048² checker (32 texels per square, as above) at 1024x768. Not a shipped test scene: it lives
# with the other big bench scene in scenes/bench/.
SCALE = scene(
    "The checkerboard floor at scale: a 2048x2048 texture on the grazing plane at 1024x768, for "
    "samples per second against llvmpipe and OpenImageIO.",
    [dict(CHECKER, size=[2048, 2048], cells=64)], [floor("checker")], camera())
SCALE["image"].update(width=1024, height=768)
write("bench/texture_scale.json", SCALE)
