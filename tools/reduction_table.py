#!/usr/bin/env python3
"""Prints the Markdown table of docs/clip-formats.md ("Reduction results"): `sinew convert --json`
on every animated asset at the default tolerance (1 mm at 10 cm), per clip, twice for the files
whose unit is not the metre: with the glTF default (1 unit = 1 m, as a tool that trusts the file
would) and with their real unit (--unit: centimetres; CMU's BVH unit, 0.056444 m, the usual
conversion of its inches / 0.45).

Usage: tools/reduction_table.py [SINEW]   (default build/dev/apps/sinew/sinew)
"""
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
UNITS = {"Fox/Fox.glb": 0.01, "PabLocomotion/locomotions.fbx": 0.01, "PabLocomotion/skeleton.fbx": 0.01,
         "Pirouette/pirouette.bvh": 0.01, "CMU_01_01/01_01.bvh": 0.056444}
FILES = ["Fox/Fox.glb", "CesiumMan/CesiumMan.glb", "RiggedSimple/RiggedSimple.glb", "RiggedFigure/RiggedFigure.glb",
         "SimpleSkin/SimpleSkin.gltf", "InterpolationTest/InterpolationTest.glb", "BoxAnimated/BoxAnimated.glb",
         "RobotExpressive/RobotExpressive.glb", "Greenman/greenman.glb",
         "AssimpAnimationWithSkeleton/animation_with_skeleton.fbx", "PabLocomotion/skeleton.fbx",
         "PabLocomotion/locomotions.fbx", "Stormtrooper/stormtrooper.dae", "Pirouette/pirouette.bvh",
         "CMU_01_01/01_01.bvh"]


def main() -> int:
    sinew = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build/dev/apps/sinew/sinew")
    print("| file | unit (m) | clip | keys | kept | kept % | max error (m) | p99 error (m) | passes | reduce (ms) |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as scratch:
        runs = [(name, 1.0) for name in FILES] + [(name, UNITS[name]) for name in FILES if name in UNITS]
        for name, unit in runs:
            out = pathlib.Path(scratch) / "out.sinew"
            r = subprocess.run([sinew, "convert", str(ROOT / "assets" / name), str(out), "--json", "--repeat", "1",
                                "--no-meshes", "--unit", str(unit)], capture_output=True, text=True)
            if r.returncode != 0:
                print("| %s | (failed: %s) |" % (name, r.stderr.strip()))
                continue
            doc = json.loads(r.stdout)
            for c in doc["clips"]:
                if c["keys_before"] == 0:
                    continue
                print("| %s | %g | %s | %d | %d | %.0f | %.3g | %.3g | %d | %.1f |" % (
                    name, unit, c["name"], c["keys_before"], c["keys_after"], 100.0 * c["keys_after"] / c["keys_before"],
                    c["max_error_m"], c["p99_error_m"], c["passes"], 1000 * c["reduce_seconds"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
