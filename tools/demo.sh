#!/usr/bin/env bash
# The demo: what Sinew does with a bundled character, in the terminal, then the thesis's robot
# driven by its locomotion graph: in the viewer when a display exists, else rendered to a GIF.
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
    m=s["model"][h]; t=s["time"]; print(f"  t={t:.2f} s  head at ({m[12]:7.2f}, {m[13]:7.2f}, {m[14]:7.2f})")'
echo
echo "== sinew bench: Walk+Run blend, 1000 characters x 100 frames"
"$sinew" bench assets/Fox/Fox.glb --clips Walk,Run --frames 100 --characters 1000 --json
echo
graph=examples/robot-locomotion.json
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  echo "== sinew view $graph: the robot, driven by its locomotion graph"
  echo "   W/S or Up/Down: walk / brake, Shift: run, A/D or Left/Right: turn, Space: jump,"
  echo "   1/2: wave/punch; the panel shows the state machine and edits its parameters. Esc quits."
  "$sinew" view "$graph" --travel-per-speed 2.2
else
  script=examples/scripts/robot-demo.json
  mkdir -p out
  out=out/robot-demo.gif
  echo "== no display: sinew graph run $graph --script $script --render $out"
  echo "   (idle, walk from 1 s, run from 3 s, jump at 4.2 s, stop at 6 s, wave at 7 s)"
  "$sinew" graph run "$graph" --script "$script" --fps 25 --duration 9 --render "$out"
  echo "$PWD/$out"
fi
