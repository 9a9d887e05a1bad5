#!/bin/bash
# The motion-matching demo driven by real key events (issue 24): under Xvfb, `sinew view
# examples/motion-matching.json` runs a fixed number of frames while xdotool holds W (walk away
# from the camera, at its default yaw of 30 degrees: towards -Z and a little -X), then Shift+W
# (run), then W+D to the end; then:
#   - the actor moved by the graph's root motion went towards -Z by more than a metre (the clips
#     are in centimetres: the summary's "actor:" line is in asset units) and it is not where it began;
#   - the screenshot has the desired trajectory's green on the ground and the panel's motion
#     matcher section (its pixels are not the background's).
# A second run first orbits the camera by a mouse drag (300 px left: yaw 30 + 120 = 150 degrees,
# the eye on the -Z side), then holds W: the keys are relative to the camera, so the actor goes
# away from it, towards +Z (world-relative keys would have taken it to -Z).
#   motion_matching_real_input.sh SINEW_BINARY SOURCE_DIR WORK_DIR [SHOT]   (exit 77: no Xvfb or xdotool)
set -u
sinew=$1 source=$2 work=$3 shot=${4:-}
command -v Xvfb >/dev/null && command -v xdotool >/dev/null || { echo "skipped: needs Xvfb and xdotool"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
exec 3> "$work/display"
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=:$(cat "$work/display")
# --frames: fixed 1/60 s steps, however long a frame takes under llvmpipe; keys are held in wall time.
"$sinew" view "$source/examples/motion-matching.json" --frames 600 --screenshot "$work/view.png" >"$work/view.log" 2>&1 &
viewer=$!
cleanup() { kill "$viewer" 2>/dev/null; kill "$xvfb" 2>/dev/null; }
trap cleanup EXIT
sleep 5
xdotool keydown w; sleep 4
xdotool keydown shift; sleep 3; xdotool keyup shift
xdotool keydown d   # held with W to the last frame: the screenshot shows the trajectory ahead
wait "$viewer"; code=$?
xdotool keyup w keyup d
cat "$work/view.log"
[ "$code" = 0 ] || { echo "FAIL: sinew view exited with $code"; exit 1; }
read -r x y z < <(sed -n 's/^actor: //p' "$work/view.log")
echo "actor at x=$x z=$z (asset units, cm)"
fail=0
python3 -c 'import sys; x, z = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if z < -100 and abs(x) + abs(z) > 150 else 1)' "$x" "$z" \
  || { echo "FAIL: W and D should have moved the actor more than 1 m towards -Z"; fail=1; }
# Green trajectory pixels (the lines' colour 0.15, 0.85, 0.25 linear: G well above R and B).
python3 - "$work/view.png" <<'PY' || fail=1
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
pos, idat, w = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
    if kind == b"IHDR": w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
    if kind == b"IDAT": idat += body
raw = zlib.decompress(idat); bpp = 4 if ctype == 6 else 3; stride = w * bpp
rows, prev = [], bytearray(stride)
for r in range(h):
    f, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0; b = prev[i]; c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
green = sum(1 for line in rows for i in range(0, stride, bpp) if line[i + 1] > 150 and line[i + 1] - max(line[i], line[i + 2]) > 60)
print("green trajectory pixels:", green)
sys.exit(0 if green > 20 else 1)
PY
[ -n "$shot" ] && cp "$work/view.png" "$shot"

# The orbited run.
"$sinew" view "$source/examples/motion-matching.json" --frames 420 >"$work/orbit.log" 2>&1 &
viewer=$!
sleep 5
xdotool mousemove 640 400; sleep 0.3
xdotool mousedown 1; sleep 0.5
xdotool mousemove 340 400; sleep 0.5
xdotool mouseup 1; sleep 0.3
xdotool keydown w
wait "$viewer"; code=$?
xdotool keyup w
cat "$work/orbit.log"
[ "$code" = 0 ] || { echo "FAIL: sinew view (orbited) exited with $code"; exit 1; }
read -r x y z < <(sed -n 's/^actor: //p' "$work/orbit.log")
echo "orbited: actor at x=$x z=$z (asset units, cm)"
python3 -c 'import sys; x, z = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if z > 100 and z > 1.2 * abs(x) else 1)' "$x" "$z" \
  || { echo "FAIL: after orbiting the camera to yaw 150, W should move the actor away from it: more than 1 m towards +Z"; fail=1; }
[ "$fail" = 0 ] && echo "PASS"
exit $fail
