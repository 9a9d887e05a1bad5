#!/usr/bin/env python3
"""Writes examples/models/twist-cylinder.gltf: issue 22's two-bone cylinder (the mesh of
tests/support/two_bone_cylinder.hpp) with two clips, "twist" (joint 1 turns 0 -> 180 degrees about
the cylinder's axis over 1 s) and "bend" (0 -> 90 degrees about z over 1 s), for comparing linear
blend and dual-quaternion skinning with `sinew pose --vertices --skinning lbs|dqs` and
`sinew render --skinning lbs|dqs`. Standard library only; run from the repository root."""
import base64
import json
import math
import struct
import sys

SEGMENTS, RINGS, RADIUS, SPACING = 64, 32, 0.25, 1.0 / 16.0


def ring_x(r):
    return -1.0 + SPACING * r


def joint1_weight(x):
    return min(1.0, max(0.0, x + 0.5))


def build():
    pos, nrm, joints, weights = [], [], [], []

    def add(p, n):
        pos.append(p)
        nrm.append(n)
        w1 = joint1_weight(p[0])
        joints.append((0, 1, 0, 0))
        weights.append((1.0 - w1, w1, 0.0, 0.0))

    for r in range(RINGS):
        for s in range(SEGMENTS):
            a = 2.0 * math.pi * s / SEGMENTS
            cy, cz = math.cos(a), math.sin(a)
            add((ring_x(r), RADIUS * cy, RADIUS * cz), (0.0, cy, cz))
    first_cap = len(pos)
    add((ring_x(0), 0.0, 0.0), (-1.0, 0.0, 0.0))
    add((ring_x(RINGS - 1), 0.0, 0.0), (1.0, 0.0, 0.0))

    def v(r, s):
        return r * SEGMENTS + s % SEGMENTS

    idx = []
    for r in range(RINGS - 1):
        for s in range(SEGMENTS):
            a, b, c, d = v(r, s), v(r, s + 1), v(r + 1, s), v(r + 1, s + 1)
            idx += [a, b, d, a, d, c]
    for s in range(SEGMENTS):
        idx += [first_cap, v(0, s + 1), v(0, s)]
        idx += [first_cap + 1, v(RINGS - 1, s), v(RINGS - 1, s + 1)]
    return pos, nrm, joints, weights, idx


def quat_axis(axis, degrees):
    h = math.radians(degrees) / 2.0
    s = math.sin(h)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(h))  # glTF: x, y, z, w


def main():
    pos, nrm, joints, weights, idx = build()
    blob = bytearray()
    views, accessors = [], []

    def add_view(data, target=None):
        while len(blob) % 4:
            blob.append(0)
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
        if target:
            view["target"] = target
        blob.extend(data)
        views.append(view)
        return len(views) - 1

    def add_accessor(data, component, count, kind, target=None, minmax=None):
        acc = {"bufferView": add_view(data, target), "componentType": component, "count": count, "type": kind}
        if minmax:
            acc["min"], acc["max"] = minmax
        accessors.append(acc)
        return len(accessors) - 1

    f = lambda rows: b"".join(struct.pack("<%df" % len(r), *r) for r in rows)
    lo = [min(p[i] for p in pos) for i in range(3)]
    hi = [max(p[i] for p in pos) for i in range(3)]
    a_pos = add_accessor(f(pos), 5126, len(pos), "VEC3", 34962, (lo, hi))
    a_nrm = add_accessor(f(nrm), 5126, len(nrm), "VEC3", 34962)
    a_jnt = add_accessor(b"".join(struct.pack("<4H", *j) for j in joints), 5123, len(joints), "VEC4", 34962)
    a_wgt = add_accessor(f(weights), 5126, len(weights), "VEC4", 34962)
    a_idx = add_accessor(struct.pack("<%dI" % len(idx), *idx), 5125, len(idx), "SCALAR", 34963)
    # Inverse binds: root at x = -1, joint at x = 0 (column-major).
    ibm = [(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1), (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)]
    a_ibm = add_accessor(f(ibm), 5126, 2, "MAT4")

    def clip(name, axis, degrees_at):
        times = [t for t, _ in degrees_at]
        a_t = add_accessor(f([(t,) for t in times]), 5126, len(times), "SCALAR", None, ([min(times)], [max(times)]))
        a_r = add_accessor(f([quat_axis(axis, d) for _, d in degrees_at]), 5126, len(times), "VEC4")
        return {"name": name, "samplers": [{"input": a_t, "output": a_r, "interpolation": "LINEAR"}],
                "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}]}

    # Keys every 45 degrees: LINEAR slerp between them is the same turn about one axis.
    twist = clip("twist", (1, 0, 0), [(i / 4.0, 45.0 * i) for i in range(5)])
    bend = clip("bend", (0, 0, 1), [(i / 2.0, 45.0 * i) for i in range(3)])
    doc = {
        "asset": {"version": "2.0", "generator": "sinew tools/make_twist_cylinder.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "root", "translation": [-1, 0, 0], "children": [1]},
            {"name": "joint", "translation": [1, 0, 0]},
            {"name": "cylinder", "mesh": 0, "skin": 0},
        ],
        "skins": [{"joints": [0, 1], "inverseBindMatrices": a_ibm, "skeleton": 0}],
        "meshes": [{"name": "two_bone_cylinder", "primitives": [{
            "attributes": {"POSITION": a_pos, "NORMAL": a_nrm, "JOINTS_0": a_jnt, "WEIGHTS_0": a_wgt},
            "indices": a_idx, "material": 0}]}],
        "materials": [{"name": "cylinder", "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.55, 0.25, 1.0]}}],
        "animations": [twist, bend],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    }
    out = sys.argv[1] if len(sys.argv) > 1 else "examples/models/twist-cylinder.gltf"
    with open(out, "w") as fh:
        json.dump(doc, fh, separators=(",", ":"))
        fh.write("\n")
    print(out)


if __name__ == "__main__":
    main()
