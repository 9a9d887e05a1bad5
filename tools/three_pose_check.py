#!/usr/bin/env python3
"""Compare three.js's poses of a .glb file with `sinew pose` on another file of the same character.

    tools/three_pose_check.py OUT.glb REFERENCE.sinew CLIP T1,T2,... --three-dir DIR [--sinew build/dev/apps/sinew/sinew]

three.js (GLTFLoader + AnimationMixer, tools/three_pose.mjs, run with node from --three-dir, a
folder where `npm install three` was run: the script is copied there so that its imports resolve)
reads OUT.glb; `sinew pose` reads REFERENCE (for
`sinew retarget`, its .sinew output: the in-memory result) and OUT.glb (to learn which glTF node
each joint is). Prints the largest difference of a joint's model matrix, each entry relative to
its column's largest (at least 1), over every joint and time, and of a skinned vertex relative to
the character's size (the extent of the vertices); exits 1 when either is above --tolerance (1e-5).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
from collections import defaultdict


def sinew_pose(sinew, file, clip, times):
    out = subprocess.run([sinew, "pose", file, "--clip", clip, "--time", times, "--json", "--vertices"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def keyed(joints):
    seen = defaultdict(int)
    keys = []
    for j in joints:
        keys.append((j["name"], seen[j["name"]]))
        seen[j["name"]] += 1
    return keys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("glb")
    ap.add_argument("reference")
    ap.add_argument("clip")
    ap.add_argument("times")
    ap.add_argument("--sinew", default="build/dev/apps/sinew/sinew")
    ap.add_argument("--tolerance", type=float, default=1e-5)
    ap.add_argument("--three-dir", required=True)
    a = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    script = os.path.join(a.three_dir, "sinew_three_pose.mjs")
    shutil.copyfile(os.path.join(here, "three_pose.mjs"), script)
    three = json.loads(subprocess.run(["node", script, os.path.abspath(a.glb), a.clip, a.times, "--vertices"], check=True,
                                      capture_output=True, text=True).stdout)
    ref = sinew_pose(a.sinew, a.reference, a.clip, a.times)
    glb = sinew_pose(a.sinew, a.glb, a.clip, a.times)
    node_of = {k: j["node"] for k, j in zip(keyed(glb["joints"]), glb["joints"])}
    worst, where = 0.0, None
    for s, (rs, ts) in enumerate(zip(ref["samples"], three["samples"])):
        for key, m in zip(keyed(ref["joints"]), rs["model"]):
            t = ts["nodes"][str(node_of[key])]
            for col in range(4):
                size = max(1.0, *(abs(m[col * 4 + r]) for r in range(4)))
                for r in range(4):
                    d = abs(m[col * 4 + r] - t[col * 4 + r]) / size
                    if d > worst:
                        worst, where = d, (rs["time"], key[0])
    worst_vertex, count = 0.0, 0
    for rs, ts in zip(ref["samples"], three["samples"]):
        rv, tv = rs["vertices"], ts["vertices"]
        if len(rv) != len(tv):
            print(f"vertex counts differ: sinew {len(rv)}, three.js {len(tv)}")
            return 1
        count = len(rv)
        lo = [min(p[c] for p in rv) for c in range(3)]
        hi = [max(p[c] for p in rv) for c in range(3)]
        size = max(1e-9, max(h - l for h, l in zip(hi, lo)))
        for p, q in zip(rv, tv):
            worst_vertex = max(worst_vertex, max(abs(p[c] - q[c]) for c in range(3)) / size)
    print(f"{a.glb} clip {a.clip}: {len(ref['joints'])} joints x {len(ref['samples'])} times, "
          f"largest difference three.js vs sinew pose {worst:.3g} (at t={where[0]}, joint {where[1]}); "
          f"{count} skinned vertices: {worst_vertex:.3g} of the size")
    return 0 if worst <= a.tolerance and worst_vertex <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
