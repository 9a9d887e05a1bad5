#!/usr/bin/env bash
# The demo: what Sinew does with a bundled character, in the terminal.
set -euo pipefail
build=$1
sinew=$build/apps/sinew/sinew
cd "$(dirname "$0")/.."
echo "== sinew inspect assets/Fox/Fox.glb"
"$sinew" inspect assets/Fox/Fox.glb
echo
echo "== sinew pose: the Fox's head (joint b_Head_05) over one Run cycle, model space (metres*100)"
"$sinew" pose assets/Fox/Fox.glb --clip Run --time 0,0.29,0.58,0.87,1.16 --json |
  python3 -c 'import json,sys
d=json.load(sys.stdin); h=[j["name"] for j in d["joints"]].index("b_Head_05")
for s in d["samples"]:
    m=s["model"][h]; print(f"  t={s[\"time\"]:.2f} s  head at ({m[12]:7.2f}, {m[13]:7.2f}, {m[14]:7.2f})")'
echo
echo "== sinew bench: Walk+Run blend, 1000 characters x 100 frames"
"$sinew" bench assets/Fox/Fox.glb --clips Walk,Run --frames 100 --characters 1000 --json
