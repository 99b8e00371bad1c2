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


T = 0.1  # thickness of the walls between rooms


def flip(q):
    return {**q, "vertices": q["vertices"][::-1]}


def facing(q, direction):
    """q wound so that its front (counter-clockwise as seen) looks along `direction`."""
    v = q["vertices"]
    n = [0.0, 0.0, 0.0]  # Newell's normal
    for k in range(len(v)):
        a, b = v[k], v[(k + 1) % len(v)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return q if sum(x * y for x, y in zip(n, direction)) > 0 else flip(q)


def wall(axis, at, lo, hi, door, colour, label, thick):
    """A wall across `axis` (0: the plane x = at, running along z; 2: z = at, along x) from lo to
    hi, with an optional doorway centred at lo + door. An outer wall is one face looking +axis;
    a wall between rooms is a slab of thickness T with a face towards each room and, in the
    doorway, the jambs and the lintel's underside, so every polygon faces where it is seen from
    and back-face culling is exact."""
    def p(a, y, b):  # a across the wall, b along it
        return [a, y, b] if axis == 0 else [b, y, a]

    def face(a, b0, b1, y0, y1, name):  # a quad in the wall's plane at `a`, facing +axis
        q = quad(p(a, y0, b1), p(a, y0, b0), p(a, y1, b0), p(a, y1, b1), colour, name)
        return q if axis == 0 else flip(q)

    # Beside a door the wall is cut at the lintel's height too, so that every edge is shared
    # whole by its neighbour: a T-junction would leave sub-pixel cracks after snapping.
    a, b = (0, 0) if door is None else (lo + door - DOOR_W / 2, lo + door + DOOR_W / 2)
    pieces = [(lo, hi, 0, H, "")] if door is None else [
        (lo, a, 0, DOOR_H, " left"), (lo, a, DOOR_H, H, " left top"),
        (b, hi, 0, DOOR_H, " right"), (b, hi, DOOR_H, H, " right top"),
        (a, b, DOOR_H, H, " lintel")]
    out = []
    for b0, b1, y0, y1, part in pieces:
        if not thick:
            out.append(face(at, b0, b1, y0, y1, label + part))
            continue
        out.append(face(at + T / 2, b0, b1, y0, y1, label + part + " (+)"))
        out.append(flip(face(at - T / 2, b0, b1, y0, y1, label + part + " (-)")))
    if thick and door is not None:

        def jamb(at_b, name):
            return quad(p(at - T / 2, 0, at_b), p(at + T / 2, 0, at_b),
                        p(at + T / 2, DOOR_H, at_b), p(at - T / 2, DOOR_H, at_b), colour, name)

        along = p(0, 0, 1)  # the direction along the wall
        out.append(facing(jamb(a, label + " jamb a"), along))  # both look into the doorway
        out.append(facing(jamb(b, label + " jamb b"), [-x for x in along]))
        out.append(facing(quad(p(at - T / 2, DOOR_H, a), p(at - T / 2, DOOR_H, b), p(at + T / 2, DOOR_H, b),
                               p(at + T / 2, DOOR_H, a), colour, label + " lintel underside"), [0, -1, 0]))
    return out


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
            colour = [0.45 + 0.1 * i, 0.6 - 0.08 * j, 0.5 + 0.05 * ((i + j) % 3)]
            door = X_DOORS.get((i - 1, j)) if 0 < i < NX else None
            quads = wall(0, i * W, j * D, (j + 1) * D, door, colour, f"wall x{i} z{j}", 0 < i < NX)
            if i == NX:
                quads = [flip(q) for q in quads]  # the outer wall at the far end faces -x, inwards
            polygons += quads
            if door is not None:
                zc = j * D + door
                portals.append({"between": [name(i - 1, j), name(i, j)],
                                "min": [i * W, 0, zc - DOOR_W / 2], "max": [i * W, DOOR_H, zc + DOOR_W / 2]})
    for j in range(NZ + 1):
        for i in range(NX):
            colour = [0.35 + 0.05 * i, 0.45 + 0.12 * j, 0.7 - 0.05 * i]
            door = Z_DOORS.get((i, j - 1)) if 0 < j < NZ else None
            quads = wall(2, j * D, i * W, (i + 1) * W, door, colour, f"wall z{j} x{i}", 0 < j < NZ)
            if j == NZ:
                quads = [flip(q) for q in quads]  # faces -z, inwards
            polygons += quads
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
