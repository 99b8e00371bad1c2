#!/usr/bin/env python3
"""Writes scenes/rooms.json: a floor of 4 x 3 rooms joined by doorways, for from-region
visibility (cells and portals) and culling. Row 0 has doors in a straight line, so one sees far
along it; elsewhere doors are offset, so sight lines through two or three doors are cut off."""
import json
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "scenes" / "rooms.json"
NX, NZ, W, D, H = 4, 3, 4.0, 4.0, 3.0
DOOR_W, DOOR_H = 1.0, 2.2

# Doors in walls x = (i + 1) W between room (i, j) and (i + 1, j): key (i, j) -> door centre z
# offset within the room's depth; doors in walls z = (j + 1) D: key (i, j) -> centre x offset.
X_DOORS = {(0, 0): 2.0, (1, 0): 2.0, (2, 0): 2.0, (0, 1): 0.9, (2, 1): 3.1, (1, 2): 0.8}
Z_DOORS = {(0, 0): 3.0, (2, 0): 1.0, (1, 1): 3.2, (3, 1): 0.8, (0, 1): 2.0}


def name(i, j):
    return f"room_{i}_{j}"


def quad(a, b, c, d, colour, label):
    return {"name": label, "color": colour, "vertices": [a, b, c, d]}


def both_sides(quads):
    """Each wall quad once per side (reversed winding behind), so every polygon faces the room
    it is seen from and back-face culling is exact here."""
    out = []
    for q in quads:
        out.append(q)
        out.append({**q, "name": q["name"] + " (back)", "vertices": q["vertices"][::-1]})
    return out


def wall_x(x, z0, z1, door, colour, label):
    """A wall in the plane x = const from z0 to z1, with an optional doorway centred at z0+door."""
    if door is None:
        return [quad([x, 0, z0], [x, 0, z1], [x, H, z1], [x, H, z0], colour, label)]
    a, b = z0 + door - DOOR_W / 2, z0 + door + DOOR_W / 2
    return [quad([x, 0, z0], [x, 0, a], [x, H, a], [x, H, z0], colour, label + " left"),
            quad([x, 0, b], [x, 0, z1], [x, H, z1], [x, H, b], colour, label + " right"),
            quad([x, DOOR_H, a], [x, DOOR_H, b], [x, H, b], [x, H, a], colour, label + " lintel")]


def wall_z(z, x0, x1, door, colour, label):
    if door is None:
        return [quad([x0, 0, z], [x1, 0, z], [x1, H, z], [x0, H, z], colour, label)]
    a, b = x0 + door - DOOR_W / 2, x0 + door + DOOR_W / 2
    return [quad([x0, 0, z], [a, 0, z], [a, H, z], [x0, H, z], colour, label + " left"),
            quad([b, 0, z], [x1, 0, z], [x1, H, z], [b, H, z], colour, label + " right"),
            quad([a, DOOR_H, z], [b, DOOR_H, z], [b, H, z], [a, H, z], colour, label + " lintel")]


def crate(cx, cz, s, h, colour, label):
    """A box as an indexed mesh: one object, so frustum culling tests it as a whole."""
    v = [[cx - s, 0, cz - s], [cx + s, 0, cz - s], [cx + s, 0, cz + s], [cx - s, 0, cz + s],
         [cx - s, h, cz - s], [cx + s, h, cz - s], [cx + s, h, cz + s], [cx - s, h, cz + s]]
    faces = [[0, 1, 2, 3], [4, 7, 6, 5], [0, 4, 5, 1], [1, 5, 6, 2], [2, 6, 7, 3], [3, 7, 4, 0]]  # outwards
    return {"name": label, "color": colour, "vertices": v, "faces": faces}


def main():
    polygons, meshes, cells, portals = [], [], [], []
    for j in range(NZ):
        for i in range(NX):
            x0, z0 = i * W, j * D
            tint = 0.35 + 0.15 * ((i + j) % 3)
            floor = [0.2 + 0.1 * i, tint * 0.6, 0.2 + 0.1 * j]
            polygons.append(quad([x0, 0, z0], [x0, 0, z0 + D], [x0 + W, 0, z0 + D], [x0 + W, 0, z0],
                                 floor, f"{name(i, j)} floor"))
            polygons.append(quad([x0, H, z0], [x0 + W, H, z0], [x0 + W, H, z0 + D], [x0, H, z0 + D],
                                 [0.55, 0.55, 0.6], f"{name(i, j)} ceiling"))
            cells.append({"name": name(i, j), "min": [x0, 0, z0], "max": [x0 + W, H, z0 + D]})
            meshes.append(crate(x0 + 1.0 + 0.5 * ((i * 3 + j) % 4), z0 + 1.2 + 0.4 * ((i + 2 * j) % 3),
                                0.35, 0.9 + 0.2 * (i % 2), [0.8, 0.45 + 0.1 * j, 0.2 + 0.15 * i],
                                f"{name(i, j)} crate"))
    for j in range(NZ):
        for i in range(NX + 1):
            wall = [0.45 + 0.1 * i, 0.6 - 0.08 * j, 0.5 + 0.05 * ((i + j) % 3)]
            door = X_DOORS.get((i - 1, j)) if 0 < i < NX else None
            quads = wall_x(i * W, j * D, (j + 1) * D, door, wall, f"wall x{i} z{j}")
            if i == 0:
                quads = [{**q, "vertices": q["vertices"][::-1]} for q in quads]  # face +x, inwards
            polygons += both_sides(quads) if 0 < i < NX else quads
            if door is not None:
                zc = j * D + door
                portals.append({"between": [name(i - 1, j), name(i, j)],
                                "min": [i * W, 0, zc - DOOR_W / 2], "max": [i * W, DOOR_H, zc + DOOR_W / 2]})
    for j in range(NZ + 1):
        for i in range(NX):
            door = Z_DOORS.get((i, j - 1)) if 0 < j < NZ else None
            quads = wall_z(j * D, i * W, (i + 1) * W, door,
                           [0.35 + 0.05 * i, 0.45 + 0.12 * j, 0.7 - 0.05 * i], f"wall z{j} x{i}")
            if j == NZ:
                quads = [{**q, "vertices": q["vertices"][::-1]} for q in quads]  # face -z, inwards
            polygons += both_sides(quads) if 0 < j < NZ else quads
            if door is not None:
                xc = i * W + door
                portals.append({"between": [name(i, j - 1), name(i, j)],
                                "min": [xc - DOOR_W / 2, 0, j * D], "max": [xc + DOOR_W / 2, DOOR_H, j * D]})
    scene = {
        "description": "From-region visibility: a floor of 4 x 3 rooms (cells) joined by doorways "
                       "(portals). Row 0's doors line up, so the camera in room_0_0 sees along "
                       "it; other doors are offset and cut sight lines off. Each room has a "
                       "crate (one mesh object).",
        "image": {"width": 320, "height": 240},
        "camera": {"eye": [0.6, 1.6, 2.2], "target": [16.0, 1.2, 1.6], "fovy": 60, "near": 0.05, "far": 60},
        "polygons": polygons,
        "meshes": meshes,
        "cells": cells,
        "portals": portals,
    }
    OUT.write_text(json.dumps(scene, indent=1) + "\n")


if __name__ == "__main__":
    main()
