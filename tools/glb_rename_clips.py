#!/usr/bin/env python3
"""Copies a .glb with some animations renamed, e.g. for the ozz anchor's `build.sh --extra`,
which wants clips named walk and run:

    tools/glb_rename_clips.py assets/RobotExpressive/RobotExpressive.glb robot-walkrun.glb Walking=walk Running=run
    tools/glb_rename_clips.py assets/CesiumMan/CesiumMan.glb cesium-walk.glb '#0=walk'

`#N=name` names the N-th animation (0-based), named or not.

Only the JSON chunk changes (padded with spaces to 4 bytes, as the spec asks); the binary chunk
is copied as it is.
"""
import json
import struct
import sys


def main() -> int:
    if len(sys.argv) < 4 or any("=" not in a for a in sys.argv[3:]):
        print(__doc__, file=sys.stderr)
        return 2
    src, dst = sys.argv[1], sys.argv[2]
    renames = dict(a.split("=", 1) for a in sys.argv[3:])
    data = open(src, "rb").read()
    magic, version, _ = struct.unpack_from("<III", data, 0)
    json_len, json_type = struct.unpack_from("<II", data, 12)
    if magic != 0x46546C67 or json_type != 0x4E4F534A:
        print(f"{src}: not a binary glTF with a JSON first chunk", file=sys.stderr)
        return 1
    doc = json.loads(data[20:20 + json_len])
    found = set()
    for index, anim in enumerate(doc.get("animations", [])):
        key = f"#{index}" if f"#{index}" in renames else anim.get("name")
        if key in renames:
            found.add(key)
            anim["name"] = renames[key]
    missing = set(renames) - found
    if missing:
        print(f"{src}: no animation named {', '.join(sorted(missing))}", file=sys.stderr)
        return 1
    chunk = json.dumps(doc, separators=(",", ":")).encode()
    chunk += b" " * (-len(chunk) % 4)
    rest = data[20 + json_len:]
    header = struct.pack("<III", magic, version, 12 + 8 + len(chunk) + len(rest))
    open(dst, "wb").write(header + struct.pack("<II", len(chunk), json_type) + chunk + rest)
    return 0


if __name__ == "__main__":
    sys.exit(main())
