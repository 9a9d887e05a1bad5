#!/bin/bash
# The editor's real-input test (issue 23): under Xvfb, xdotool moves the mouse and presses keys to
# build a two-state machine in `sinew edit` from a new file (a speed parameter; states idle and
# walk playing Idle and Walking; a transition idle -> walk on "speed > 0.1"; the root wired by
# dragging from the output's pin onto the machine's box), saves it with Ctrl+S, and then:
#   - the saved file runs in `sinew graph run` and is in walk after speed is set to 1 at t = 1 s;
#   - the screenshot's pixels show the new machine box (its fill) with the idle row lit green;
# then, on examples/robot-blendspace-2d.json, drags a blend-space sample and a box and saves:
#   - the file checks, the sample moved, the box positions are saved (see part 2 below).
# The widget positions are those of the editor's fixed layout at 1600x900 (docs/editor.md).
#   editor_real_input.sh SINEW_BINARY ASSETS_DIR WORK_DIR [SHOTS_DIR]   (exit 77: no Xvfb or xdotool)
# With SHOTS_DIR, the editor window after each step is kept there as editor-step-N.png (the
# walkthrough's pictures in docs/editor.md).
set -u
sinew=$1 assets=$2 work=$3 shots=${4:-}
command -v Xvfb >/dev/null && command -v xdotool >/dev/null && command -v import >/dev/null || { echo "skipped: needs Xvfb, xdotool, ImageMagick"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
exec 3> "$work/display"
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=:$(cat "$work/display")
"$sinew" edit "$work/two.json" --asset "$assets/RobotExpressive/RobotExpressive.glb" >"$work/edit.log" 2>&1 &
editor=$!
cleanup() { kill "$editor" 2>/dev/null; kill "$xvfb" 2>/dev/null; }
trap cleanup EXIT
sleep 5
# One frame can take a quarter of a second under llvmpipe on a loaded machine: keys are held
# across frames, and every step waits.
click() { xdotool mousemove "$1" "$2" click 1; sleep 0.8; }
typein() { click "$1" "$2"; xdotool type --delay 100 "$3"; sleep 0.5; }
enter() { xdotool keydown Return; sleep 0.6; xdotool keyup Return; sleep 1.0; }
step=0
# The palette lists every kind but clip, three to a row (rows 23 px apart): the panels below it
# (parameters, properties) move down a row for every row past the third. The kinds are counted
# from the table (include/sinew/graph/node_kinds.hpp, one X(Name) line each).
kinds=$(grep -c '^ *X([A-Za-z]*)' "$assets/../include/sinew/graph/node_kinds.hpp")
dy=$(( ((kinds - 1 + 2) / 3 - 3) * 23 ))
shot() { step=$((step + 1)); [ -n "$shots" ] && import -window root -crop 1080x520+515+0 "$shots/editor-step-$step.png"; }
typein 580 $((216 + dy)) speed; click 783 $((216 + dy))                       # parameter "speed" (float)
click 582 125; sleep 0.5; shot                            # palette: machine
xdotool mousemove 1135 126; sleep 0.3; xdotool mousedown 1; sleep 0.4
xdotool mousemove 1200 120; sleep 0.4; xdotool mousemove 1280 110; sleep 0.5; xdotool mouseup 1; sleep 1; shot
typein 587 $((336 + dy)) idle; enter                                # state idle
typein 765 $((336 + dy)) Idle; enter; shot                          # ... plays clip Idle
typein 587 $((359 + dy)) walk; enter                                # state walk
typein 765 $((359 + dy)) Walking; enter                             # ... plays clip Walking
typein 562 $((451 + dy)) idle; typein 640 $((451 + dy)) walk; typein 753 $((451 + dy)) "speed > 0.1"; click 865 $((451 + dy))  # the transition
shot
xdotool keydown ctrl; xdotool keydown s; sleep 0.6; xdotool keyup s; xdotool keyup ctrl; sleep 1.5
import -window root "$work/editor.png"
fail=0
[ -f "$work/two.json" ] || { echo "FAIL: Ctrl+S wrote no file"; exit 1; }
cat "$work/two.json"
echo '{"events":[{"t":1.0,"set":{"speed":1.0}}]}' > "$work/script.json"
"$sinew" graph run "$work/two.json" --duration 2 --fps 10 --script "$work/script.json" --trace > "$work/trace.txt" || { echo "FAIL: graph run"; exit 1; }
states=$(python3 -c 'import json,sys; s={round(l["t"],1): l["state"] for l in map(json.loads, open(sys.argv[1]))}; print(s[0.5], s[1.5])' "$work/trace.txt")
echo "graph run: state at 0.5 s and at 1.5 s: $states"
[ "$states" = "idle walk" ] || { echo "FAIL: expected idle at 0.5 s and walk at 1.5 s"; fail=1; }
# The canvas: the new machine box (the editor's fill for a selected node, RGB 70,110,190: the
# palette selects what it makes) right of the output box, with its current state's row green
# (36,150,64).
count() { convert "$work/editor.png" -crop "$1" +repage -fill black +opaque "$2" -fill white -opaque "$2" -format "%[fx:round(mean*w*h)]" info:; }
node=$(count 220x80+1170+90 "rgb(70,110,190)")
live=$(count 220x80+1170+90 "rgb(36,150,64)")
echo "machine box pixels: $node node fill, $live current-state green"
[ "$node" -gt 1500 ] || { echo "FAIL: no machine box in the screenshot"; fail=1; }
[ "$live" -gt 1500 ] || { echo "FAIL: no lit state row in the screenshot"; fail=1; }
kill "$editor" 2>/dev/null; wait "$editor" 2>/dev/null

# Part 2, an example's blend space: select the space's box, drag the WalkJump sample from (2, 1)
# to about (0.5, 1) in the point editor, drag the box 60 px right on the canvas (saving every box's
# position), Ctrl+S; the saved file checks against its asset, WalkJump's position moved and the
# boxes' positions are in its "editor" object. The plot spans -0.3 to 3.3 (the samples' range and
# a tenth of it each side) over 220 px: 61 px a unit from Dance's x at 546.
sed "s#\"../assets/#\"$assets/#" "$assets/../examples/robot-blendspace-2d.json" > "$work/mood.json"
"$sinew" edit "$work/mood.json" >"$work/edit2.log" 2>&1 &
editor=$!
sleep 5
click 1200 105                                                     # the blend space's title: selected
plot_y=$((374 + dy))                                               # the samples at y = 1 in the plot
xdotool mousemove 668 $plot_y; sleep 0.4; xdotool mousedown 1; sleep 0.4
xdotool mousemove 630 $plot_y; sleep 0.4; xdotool mousemove 577 $plot_y; sleep 0.5; xdotool mouseup 1; sleep 1.2
xdotool mousemove 1200 105; sleep 0.4; xdotool mousedown 1; sleep 0.4
xdotool mousemove 1230 105; sleep 0.4; xdotool mousemove 1260 105; sleep 0.5; xdotool mouseup 1; sleep 1.2
xdotool keydown ctrl; xdotool keydown s; sleep 0.6; xdotool keyup s; xdotool keyup ctrl; sleep 1.5
"$sinew" graph check "$work/mood.json" >"$work/check2.txt" 2>&1 || { echo "FAIL: the saved blend space does not check"; cat "$work/check2.txt"; fail=1; }
moved=$(python3 -c '
import json, sys
g = json.load(open(sys.argv[1]))
x, y = g["blend_spaces"][0]["samples"][4]["position"]
p = g.get("editor", {}).get("positions", {})
print("%.2f %.2f %s %s" % (x, y, p.get("blend_spaces/mood", "none"), p.get("output", "none")))' "$work/mood.json")
echo "WalkJump's position, the box positions of mood and the output: $moved"
python3 -c '
import sys
x, y = float(sys.argv[1]), float(sys.argv[2])
sys.exit(0 if 0.35 <= x <= 0.65 and 0.9 <= y <= 1.1 else 1)' $moved || { echo "FAIL: WalkJump not moved to about (0.5, 1)"; fail=1; }
case "$moved" in *"[300, 0] [0, 0]"*) ;; *) echo "FAIL: expected mood's box at [300, 0] (240 + 60) and the output at [0, 0]"; fail=1 ;; esac
[ $fail = 0 ] && echo "editor real input: OK"
exit $fail
