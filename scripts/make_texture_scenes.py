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
    "A page of text (5x7 dot-matrix font) tilted away from the viewer: thin strokes, strongly anisotropic at the top.",
    [{"name": "text", "procedural": "text", "size": [1024, 1024], "cells": 40, "wrap": "clamp_to_border",
      "border": [1, 1, 1], "color_a": [0.02, 0.02, 0.02], "color_b": [0.95, 0.93, 0.85]}],
    [{"name": "page", "vertices": [[-1.5, 0, 1], [1.5, 0, 1], [1.5, 0, -5], [-1.5, 0, -5]],
      "uvs": [[0, 1], [1, 1], [1, 0], [0, 0]], "texture": "text"}],
    {"eye": [0, 0.8, 2.2], "target": [0, 0, -1], "fovy": 55}))

# Textured meshes, each geometry source once: an OBJ crate (vt per corner), an indexed floor
# ("uvs" per vertex) and a two-triangle sign ("uvs" per triangle corner). The same faces are also
# written as lone polygons (tests/data/scenes/texture_mesh_as_polygons.json) straight from the
# data below, so a test can check that a textured mesh renders as its polygons do. Transforms
# are scale and translate by powers of two only, so both files hold bit-identical coordinates.
CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_VT = [(0, 0), (1, 0), (1, 1), (0, 1)]
# (vertex, vt) per corner, 1-based as OBJ writes them; v = 0 at each face's top edge.
CUBE_F = [[(5, 4), (6, 3), (7, 2), (8, 1)], [(2, 4), (1, 3), (4, 2), (3, 1)],
          [(6, 4), (2, 3), (3, 2), (7, 1)], [(1, 4), (5, 3), (8, 2), (4, 1)],
          [(8, 4), (7, 3), (3, 2), (4, 1)], [(1, 1), (2, 2), (6, 3), (5, 4)]]
CRATE_SCALE, CRATE_MOVE = 1.5, (-0.75, 0.0, -0.5)
FLOOR_V = [[x, 0.0, z] for z in (-6.0, -1.0, 4.0) for x in (-6.0, -1.0, 4.0)]
FLOOR_UV = [[v[0] / 4, -v[2] / 4] for v in FLOOR_V]
FLOOR_F = [[0, 3, 4, 1], [1, 4, 5, 2], [3, 6, 7, 4], [4, 7, 8, 5]]
SIGN_T = [[[1.5, 0.25, -2.0], [3.5, 0.25, -2.5], [3.5, 2.25, -2.5]],
          [[1.5, 0.25, -2.0], [3.5, 2.25, -2.5], [1.5, 2.25, -2.0]]]
SIGN_UV = [[[0, 1], [1, 1], [1, 0]], [[0, 1], [1, 0], [0, 0]]]
MESH_TEXTURES = [
    {"name": "floor", "procedural": "checker", "size": [256, 256], "cells": 8, "wrap": "repeat"},
    {"name": "crate", "procedural": "grid", "size": [32, 32], "cells": 4, "color_a": [0.25, 0.15, 0.05],
     "color_b": [1, 1, 1]},
    {"name": "sign", "procedural": "text", "size": [256, 256], "cells": 10, "wrap": "clamp_to_border",
     "border": [1, 1, 1], "color_a": [0.02, 0.02, 0.02], "color_b": [0.95, 0.93, 0.85]}]
CRATE = {"texture": "crate", "filter": "aniso", "combine": "modulate", "color": [0.85, 0.6, 0.35]}
FLOOR = {"texture": "floor", "filter": "trilinear"}
SIGN = {"texture": "sign", "filter": "ewa", "combine": "decal", "color": [0.9, 0.2, 0.2]}
MESH_CAMERA = {"eye": [5, 3.5, 7], "target": [0, 0.5, -1], "fovy": 45}
MESH_DESCRIPTION = ("Textured meshes, one per geometry source: an OBJ crate (vt), an indexed floor "
                    "(uvs per vertex) and a two-triangle sign (uvs per corner), each naming its filter "
                    "and combine function.")


def write_crate_obj():
    lines = ["# A unit cube with a texture coordinate (vt) on every corner; faces counter-clockwise "
             "from outside.", "# Written by scripts/make_texture_scenes.py."]
    lines += [f"v {x} {y} {z}" for x, y, z in CUBE_V] + [f"vt {u} {v}" for u, v in CUBE_VT]
    lines += ["f " + " ".join(f"{v}/{t}" for v, t in face) for face in CUBE_F]
    (OUT / "meshes" / "crate.obj").write_text("\n".join(lines) + "\n")


def mesh_scene():
    return {"description": MESH_DESCRIPTION, "image": {"width": 320, "height": 240, "background": [0.6, 0.7, 0.9]},
            "camera": MESH_CAMERA, "textures": MESH_TEXTURES,
            "meshes": [
                {"name": "crate", "obj": "meshes/crate.obj",
                 "transform": {"scale": CRATE_SCALE, "translate": list(CRATE_MOVE)}, **CRATE},
                {"name": "floor", "vertices": FLOOR_V, "faces": FLOOR_F, "uvs": FLOOR_UV, **FLOOR},
                {"name": "sign", "triangles": SIGN_T, "uvs": SIGN_UV, **SIGN}]}


def polygons_scene():
    polygons = []
    for face in CUBE_F:
        verts = [[c * CRATE_SCALE + m for c, m in zip(CUBE_V[v - 1], CRATE_MOVE)] for v, _ in face]
        polygons.append({"name": "crate", "vertices": verts, "uvs": [list(CUBE_VT[t - 1]) for _, t in face], **CRATE})
    for face in FLOOR_F:
        polygons.append({"name": "floor", "vertices": [FLOOR_V[i] for i in face],
                         "uvs": [FLOOR_UV[i] for i in face], **FLOOR})
    for tri, uv in zip(SIGN_T, SIGN_UV):
        polygons.append({"name": "sign", "vertices": tri, "uvs": uv, **SIGN})
    return {"description": "texture_mesh.json's faces written as lone polygons, for "
                           "TextureMesh.RendersAsTheSameFacesWrittenAsLonePolygons.",
            "image": {"width": 320, "height": 240, "background": [0.6, 0.7, 0.9]},
            "camera": MESH_CAMERA, "textures": MESH_TEXTURES, "polygons": polygons}


write_crate_obj()
write("texture_mesh.json", mesh_scene())
(OUT.parent / "tests" / "data" / "scenes" / "texture_mesh_as_polygons.json").write_text(
    json.dumps(polygons_scene(), indent=1) + "\n")

# The bench's scale section (`workbench bench --family texture --scale`): the horizon floor with a
# 2048² checker (32 texels per square, as above) at 1024x768. Not a shipped test scene: it lives
# with the other big bench scene in scenes/bench/.
SCALE = scene(
    "The checkerboard floor at scale: a 2048x2048 texture on the grazing plane at 1024x768, for "
    "samples per second against llvmpipe and OpenImageIO.",
    [dict(CHECKER, size=[2048, 2048], cells=64)], [floor("checker")], camera())
SCALE["image"].update(width=1024, height=768)
write("bench/texture_scale.json", SCALE)
