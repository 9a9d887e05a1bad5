#!/usr/bin/env python3
"""Builds the libFuzzer seed corpora: OUT/<target>/ from assets/, examples/ and tests/data/hostile/.

Usage: fuzz/fuzz_corpus.py OUT   (./run fuzz passes build/fuzz/corpus)

Nothing is copied into the repository. Besides the files as they are, it writes a few derived
seeds that are small enough to mutate quickly: .glb files re-encoded as .gltf text with a base64
data URI, BVH files cut to their first frames, a hand-written OBJ (assets/ has none), the
transition conditions of the example graphs as expression seeds, and .sinew files converted from
the Fox (skeleton and clips, raw and reduced) and RiggedSimple (with its mesh) by the `sinew` of
the build OUT is in (OUT/../apps/sinew/sinew; skipped with a note when it is not built).
"""
import base64
import hashlib
import json
import pathlib
import struct
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
# target -> (extensions taken from assets/, tests/data/hostile/ kinds)
MODELS = {
    "gltf": ([".gltf"], ["gltf"]),
    "glb": ([".glb"], ["glb"]),
    "fbx": ([".fbx"], ["fbx"]),
    "collada": ([".dae"], ["collada"]),
    "bvh": ([".bvh"], ["bvh"]),
    "obj": ([".obj"], ["obj"]),
}
OBJ_SEED = b"""# a unit cube with normals, texture coordinates and two materials
mtllib cube.mtl
o cube
v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1
vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1
vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0
g front
usemtl red
f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
g rest
usemtl blue
f 1/1/3 2/2/3 6/3/3 5/4/3
f 4/1/4 8/2/4 7/3/4 3/4/4
f 1/1/5 5/2/5 8/3/5 4/4/5
f 2/1/6 3/2/6 7/3/6 6/4/6
"""
OBJ_SEED_MINIMAL = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf -3 -2 -1\nl 1 2\np 3\n"


def put(directory: pathlib.Path, data: bytes, suffix: str = "") -> None:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / (hashlib.sha1(data).hexdigest()[:16] + suffix)).write_bytes(data)


def glb_to_gltf(data: bytes) -> bytes | None:
    """The JSON chunk of a GLB with its BIN chunk as a data URI in buffers[0]."""
    if len(data) < 20 or data[:4] != b"glTF":
        return None
    json_len, json_type = struct.unpack_from("<II", data, 12)
    if json_type != 0x4E4F534A:
        return None
    doc = json.loads(data[20:20 + json_len])
    offset = 20 + json_len
    if offset + 8 <= len(data) and doc.get("buffers"):
        bin_len, _ = struct.unpack_from("<II", data, offset)
        blob = data[offset + 8:offset + 8 + bin_len]
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    return json.dumps(doc).encode()


def bvh_cut(data: bytes, frames: int) -> bytes | None:
    """The hierarchy and the first `frames` frames, with the Frames: line to match."""
    text = data.decode("latin-1")
    head, sep, motion = text.partition("MOTION")
    if not sep:
        return None
    lines = motion.strip().splitlines()
    if len(lines) < 3:
        return None
    body = lines[3:3 + frames]
    return (head + "MOTION\nFrames: %d\n%s\n%s\n" % (len(body), lines[2], "\n".join(body))).encode("latin-1")


def native_seeds(out: pathlib.Path) -> None:
    """Converted .sinew files, written by the build's own `sinew convert`."""
    sinew = out.resolve().parent / "apps" / "sinew" / "sinew"
    if not sinew.is_file():
        print("corpus: no %s: no native seeds" % sinew, file=sys.stderr)
        return
    conversions = [("Fox/Fox.glb", ["--no-meshes", "--keys", "raw"]), ("Fox/Fox.glb", ["--no-meshes"]),
                   ("RiggedSimple/RiggedSimple.glb", ["--keys", "raw"])]
    with tempfile.TemporaryDirectory() as scratch:
        for source, args in conversions:
            target = pathlib.Path(scratch) / "seed.sinew"
            subprocess.run([str(sinew), "convert", str(ROOT / "assets" / source), str(target), *args],
                           check=True, stdout=subprocess.DEVNULL)
            put(out / "native", target.read_bytes())


def expressions(graph: dict) -> list[str]:
    found = []
    for machine in graph.get("machines", []):
        for transition in machine.get("transitions", []):
            if isinstance(transition.get("when"), str):
                found.append(transition["when"])
    return found


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = pathlib.Path(sys.argv[1])
    hostile = ROOT / "tests" / "data" / "hostile"
    assets = sorted(p for p in (ROOT / "assets").rglob("*") if p.is_file())
    for target, (extensions, kinds) in MODELS.items():
        for path in assets:
            if path.suffix.lower() in extensions:
                put(out / target, path.read_bytes())
        for kind in kinds:
            for path in sorted((hostile / kind).glob("*")):
                if path.is_file() and not path.name.endswith(".expected"):
                    put(out / target, path.read_bytes())
    for path in assets:
        if path.suffix == ".glb" and path.stat().st_size < 64 * 1024:
            text = glb_to_gltf(path.read_bytes())
            if text:
                put(out / "gltf", text)
        if path.suffix == ".bvh":
            for frames in (1, 8):
                cut = bvh_cut(path.read_bytes(), frames)
                if cut:
                    put(out / "bvh", cut)
    put(out / "obj", OBJ_SEED)
    put(out / "obj", OBJ_SEED_MINIMAL)
    native_seeds(out)

    graphs = sorted((ROOT / "examples").glob("*.json"))
    scripts = sorted((ROOT / "examples" / "scripts").glob("*.json"))
    for path in graphs:
        put(out / "graph", path.read_bytes())
        for text in expressions(json.loads(path.read_text())):
            put(out / "expression", text.encode())
    for path in scripts:
        put(out / "script", path.read_bytes())
    for kind in ("graph", "script", "expression"):
        for path in sorted((hostile / kind).glob("*")):
            if path.is_file() and not path.name.endswith(".expected"):
                put(out / kind, path.read_bytes())
    for seed in ("speed > 0.1 && !(count == 2) || grounded", "-(-x) >= state_time", "jump && normalized_time < 0.5",
                 "finished", "true", "((((1))))"):
        put(out / "expression", seed.encode())
    for directory in sorted(out.iterdir()):
        print("corpus: %-10s %4d files" % (directory.name, len(list(directory.iterdir()))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
