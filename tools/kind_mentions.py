#!/usr/bin/env python3
"""For each graph node kind, the files outside the kind's own folder that name it.

Issue 19's check of the kind table: source and headers (src/, include/, apps/, python/src/) are
read, tests and docs are not. A file names a kind when it contains one of the kind's identifiers:
its enumerator (NodeKind::kX, MotionDesc::Kind::kX, or kX in a list of the kinds), its row or ops
(kXKind, kXOps), its types (XDesc, XNode, XRuntime, BoundX, XSampleNode), its JSON keys as string
literals ("x", "xs"; not "clip", which names clips everywhere) and the accessors of its entries (xs(), .xs, add_x, x_motion, x_nodes). The
kind's own folders are src/graph/nodes/<kind>/ and include/sinew/graph/nodes/<kind>.hpp.

Usage: tools/kind_mentions.py [ROOT] [--files]   (ROOT: a checkout, default .)
"""
import os
import re
import sys

# kind folder -> (CamelCase name, the motion key, the top-level array key or None)
KINDS = {
    "clip": ("Clip", "clip", None),
    "machine": ("Machine", "machine", "machines"),
    "blend": ("Blend", "blend", "blends"),
    "blend_space": ("BlendSpace", "blend_space", "blend_spaces"),
    "layer": ("Layer", "layer", "layers"),
    "additive": ("Additive", "additive", "additives"),
    "two_bone_ik": ("TwoBoneIk", "two_bone_ik", "two_bone_iks"),
    "aim": ("Aim", "aim", "aims"),
    "foot_placement": ("FootPlacement", "foot_placement", "foot_placements"),
    "mirror": ("Mirror", "mirror", "mirrors"),
    "foot_locks": ("FootLocks", "foot_locks", None),
    "stride_warps": ("StrideWarps", "stride_warps", None),
    "orientation_warps": ("OrientationWarps", "orientation_warps", None),
}
READ = ("src", "include", "apps", "python/src")
EXTS = (".cpp", ".hpp", ".h", ".cc")


def pattern(name, key, items):
    parts = [
        rf"\b(Node)?Kind::k{name}\b", rf"\bk{name}(Kind|Ops)\b", rf"^\s*X\({name}\)",
        rf"\b{name}(Desc|Node|Runtime|SampleNode|EntryNode|EntryDesc)\b", rf"\bBound{name}\b",
        rf"\b{key}_motion\b", rf"\badd_{key}\b", rf"\b{key}_nodes\b",
    ]
    if key != "clip":  # "clip" is also a key of the clip settings, the importer's and the CLI's
        parts.append(rf'"{key}"')
    if items:
        parts += [rf'"{items}"', rf"\b{items}(_)?\(", rf"\.{items}\b", rf"\b{items}_\b"]
    return re.compile("|".join(parts), re.M)


def own(path, kind):
    return path.startswith(f"src/graph/nodes/{kind}/") or path == f"include/sinew/graph/nodes/{kind}.hpp"


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    root = args[0] if args else "."
    files = []
    for top in READ:
        for d, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if n.endswith(EXTS):
                    full = os.path.join(d, n)
                    files.append((os.path.relpath(full, root), open(full, encoding="utf-8", errors="replace").read()))
    for kind, (name, key, items) in KINDS.items():
        rx = pattern(name, key, items)
        hits = sorted(p for p, text in files if not own(p, kind) and rx.search(text))
        print(f"{kind:15} {len(hits):3}")
        if "--files" in sys.argv:
            for p in hits:
                print(f"    {p}")


if __name__ == "__main__":
    main()
