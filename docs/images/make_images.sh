#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ with `sinew render` and `sinew view` themselves.
#   docs/images/make_images.sh [path/to/sinew]      (default: build/dev/apps/sinew/sinew)
# Needs ffmpeg (GIF), ImageMagick `montage` (contact sheet) and xvfb-run (viewer screenshot).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
sinew="${1:-$root/build/dev/apps/sinew/sinew}"
out="$root/docs/images"
assets="$root/assets"
sheet="$(mktemp -d)"
trap 'rm -rf "$sheet"' EXIT
unset DISPLAY  # sinew render is headless (EGL); only the viewer gets a display, from xvfb-run

"$sinew" render "$assets/Fox/Fox.glb" --clip Run --frames 28 --fps 24 --size 480x270 --camera 70,12 --out "$out/fox-run.gif"
"$sinew" render "$assets/CesiumMan/CesiumMan.glb" --time 0.5 --size 960x540 --camera 20,10 --out "$out/cesiumman.png"
"$sinew" render "$assets/Fox/Fox.glb" --clip Run --time 0.4 --size 960x540 --skeleton --camera 70,20 \
  --out "$out/fox-skeleton.png"
"$sinew" render "$assets/RobotExpressive/RobotExpressive.glb" --clip Wave --time 0.9 --size 960x540 --skeleton \
  --camera 25,10 --out "$out/robot-skeleton.png"
"$sinew" render "$assets/Fox/Fox.glb" --clip Run --time 0.2 --size 960x540 --crowd 100 --out "$out/fox-crowd-100.png"
xvfb-run -a -s "-screen 0 1280x720x24" "$sinew" view "$assets/CesiumMan/CesiumMan.glb" --frames 40 \
  --joint Skeleton_arm_joint_L__3_ --screenshot "$out/viewer.png"
# The graph debugger mid-fade (walk -> run), frame 106 of W from 0.1 s and Shift from 1.5 s.
xvfb-run -a -s "-screen 0 1280x720x24" "$sinew" view "$root/examples/robot-locomotion.json" --frames 106 \
  --keys 0.1:W,1.5:SHIFT --screenshot "$out/graph-debugger.png" >/dev/null

# The same run -> punch switch as a crossfade and as an inertialized transition, side by side
# (examples/robot-inertialize.json: "style" 0 and 2; punch fired at 0.6 s).
for style in 0 2; do
  echo "{\"events\":[{\"t\":0,\"set\":{\"style\":$style}},{\"t\":0.6,\"fire\":\"punch\"}]}" >"$sheet/punch-$style.json"
  "$sinew" graph run "$root/examples/robot-inertialize.json" --script "$sheet/punch-$style.json" --fps 30 --duration 2 \
    --render "$sheet/punch-$style/" >/dev/null
done
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
label() { echo "crop=380:320:130:20,drawtext=fontfile=$font:text='$1':x=10:y=10:fontsize=18:fontcolor=white"; }
ffmpeg -loglevel error -y -framerate 30 -i "$sheet/punch-0/frame_%04d.png" -framerate 30 -i "$sheet/punch-2/frame_%04d.png" \
  -filter_complex "[0]$(label 'crossfade 0.3 s')[a];[1]$(label 'inertialize 0.3 s')[b];[a][b]hstack,split[x][y];[x]palettegen=max_colors=128[p];[y][p]paletteuse=dither=bayer" \
  "$out/robot-inertialize.gif"

# The robot's face following the graph while it walks and waves (examples/robot-face.json: the
# face layer's curves from parameters, a punch, blinking; README "A face that follows the graph").
"$sinew" graph run "$root/examples/robot-face.json" --script "$root/examples/scripts/robot-face.json" --duration 5.5 --fps 12 \
  --render "$out/robot-face.gif" >/dev/null
# Motion matching as a graph node (examples/motion-matching.json) on a scripted path: a run, sharp
# turns, a stop and a restart, a sidestep; the desired trajectory drawn on the ground.
"$sinew" graph run "$root/examples/motion-matching.json" --script "$root/examples/scripts/mm-path.json" --fps 12 --duration 13.5 \
  --render "$sheet/mm/" >/dev/null
ffmpeg -loglevel error -y -framerate 12 -i "$sheet/mm/frame_%04d.png" \
  -filter_complex "fps=8,scale=400:225:flags=lanczos,split[x][y];[x]palettegen=max_colors=32:stats_mode=diff[p];[y][p]paletteuse=dither=none:diff_mode=rectangle" \
  "$out/motion-matching.gif"

# The biped's walk on itself, RobotExpressive and CesiumMan (sinew render --clips-from --retarget humanoid).
pab="$assets/PabLocomotion/locomotions.fbx"
"$sinew" render "$assets/PabLocomotion/skeleton.fbx" --clips-from "$pab" --clip walk --frames 32 --fps 24 --size 320x360 \
  --camera 40,8 --out "$sheet/walk-pab/" >/dev/null
"$sinew" render "$assets/RobotExpressive/RobotExpressive.glb" --clips-from "$pab" --retarget humanoid --clip walk --frames 32 \
  --fps 24 --size 320x360 --camera 40,8 --out "$sheet/walk-robot/" >/dev/null
"$sinew" render "$assets/CesiumMan/CesiumMan.glb" --clips-from "$pab" --retarget humanoid --clip walk --frames 32 --fps 24 \
  --size 320x360 --camera 40,8 --out "$sheet/walk-cesium/" >/dev/null
walk_label() { echo "drawtext=fontfile=$font:text='$1':x=10:y=10:fontsize=15:fontcolor=white"; }
# Feet over uneven ground (examples/pab-locomotion-terrain.json on examples/steps-and-slope.ground.json):
# the whole feet chain with foot locks (left) and with the locks' weight at 0 (right), footprints on.
terrain_script="$root/examples/scripts/pab-terrain.json"
echo '{"events": [{"t": 0, "set": {"speed": 1.2, "requested_speed": 1.2, "locks": 0}}]}' >"$sheet/terrain-unlocked.json"
for run in locked unlocked; do
  script=$terrain_script
  [[ $run == unlocked ]] && script="$sheet/terrain-unlocked.json"
  "$sinew" graph run "$root/examples/pab-locomotion-terrain.json" --ground "$root/examples/steps-and-slope.ground.json" \
    --script "$script" --duration 9 --fps 30 --camera 70,12 --foot-skate LeftFootThumb1,RightFootThumb1 \
    --render "$sheet/terrain-$run/" >/dev/null
done
ffmpeg -loglevel error -y -framerate 30 -i "$sheet/terrain-locked/frame_%04d.png" -framerate 30 -i "$sheet/terrain-unlocked/frame_%04d.png" \
  -filter_complex "[0]crop=440:360:100:0,$(walk_label 'foot locks on')[a];[1]crop=440:360:100:0,$(walk_label 'foot locks off')[b];[a][b]hstack,fps=10,scale=586:240:flags=lanczos,split[x][y];[x]palettegen=max_colors=32:stats_mode=diff[p];[y][p]paletteuse=dither=none:diff_mode=rectangle" \
  "$out/pab-terrain.gif"

ffmpeg -loglevel error -y -framerate 24 -i "$sheet/walk-pab/frame_%04d.png" -framerate 24 -i "$sheet/walk-robot/frame_%04d.png" \
  -framerate 24 -i "$sheet/walk-cesium/frame_%04d.png" \
  -filter_complex "[0]$(walk_label 'PAB biped walk (source)')[a];[1]$(walk_label 'on RobotExpressive')[b];[2]$(walk_label 'on CesiumMan')[c];[a][b][c]hstack=inputs=3,split[x][y];[x]palettegen=max_colors=128[p];[y][p]paletteuse=dither=bayer" \
  "$out/retarget-walk.gif"

# Dual-quaternion skinning: the two-bone cylinder twisted half a turn and bent a quarter turn,
# linear blend skinning (left) beside dual quaternions (right); docs/render.md.
cylinder="$root/examples/models/twist-cylinder.gltf"
labels=()
for clip in twist bend; do
  for method in lbs dqs; do
    "$sinew" render "$cylinder" --clip "$clip" --time 1 --skinning "$method" --size 420x300 --camera 25,20 --no-grid \
      --out "$sheet/cylinder-$clip-$method.png" >/dev/null
    labels+=(-label "$clip 1 s, $method" "$sheet/cylinder-$clip-$method.png")
  done
done
montage "${labels[@]}" -tile 2x -geometry +3+3 -background '#1b1d22' -fill '#e0e0e0' -font "$font" -pointsize 15 \
  "$out/dqs-twist.png"

# Contact sheet: every skinned glTF, FBX and DAE of assets/ (plus rigid BoxAnimated), one frame each.
labels=()
for file in Fox/Fox.glb CesiumMan/CesiumMan.glb RiggedSimple/RiggedSimple.glb RiggedFigure/RiggedFigure.glb \
            SimpleSkin/SimpleSkin.gltf RobotExpressive/RobotExpressive.glb Greenman/greenman.glb \
            AssimpAnimationWithSkeleton/animation_with_skeleton.fbx PabLocomotion/skeleton.fbx \
            Stormtrooper/stormtrooper.dae BoxAnimated/BoxAnimated.glb; do
  name="$(basename "$file")"
  "$sinew" render "$assets/$file" --time 0.3 --size 400x300 --skeleton --out "$sheet/$name.png" >/dev/null
  labels+=(-label "$name" "$sheet/$name.png")
done
montage "${labels[@]}" -tile 4x -geometry +3+3 -background '#1b1d22' -fill '#e0e0e0' -pointsize 14 \
  "$out/contact-sheet.png"
# The editor walkthrough (docs/editor.md) and the README's editor picture: the real-input test's
# steps under Xvfb (needs xdotool; skipped without it).
if tests/apps/editor_real_input.sh "$sinew" "$assets" "$(mktemp -d)/editor" "$out" >/dev/null; then
  cp "$out/editor-step-4.png" "$out/editor.png"
else
  echo "editor pictures skipped (editor_real_input.sh failed or had no xdotool)"
fi
echo "pictures written to $out"
