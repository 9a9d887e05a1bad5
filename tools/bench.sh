#!/usr/bin/env bash
# The numbers of bench/README.md: `sinew bench` wall-clock medians and callgrind instruction
# counts per character-frame (difference of two frame counts, so loading is excluded), every key of
# the model files (`--keys raw`; bench's default reduces them on load).
# Usage: tools/bench.sh BUILD_DIR
set -euo pipefail
build=${1:-build/dev}
sinew=$build/apps/sinew/sinew
cd "$(dirname "$0")/.."

median_ns() {  # FILE CLIPS CHARACTERS -> median ns per character-frame of 5 runs
  for _ in 1 2 3 4 5; do
    "$sinew" bench "$1" --clips "$2" --frames $((20000 / $3)) --characters "$3" --threads 1 --keys raw --json
  done | python3 -c 'import json,sys; v=sorted(json.loads(l)["ns_per_character_frame"] for l in sys.stdin); print(f"{v[2]:.0f}")'
}

instructions() {  # FILE CLIPS -> instructions per character-frame
  local total=()
  for frames in 1000 3000; do
    total+=("$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$sinew" bench "$1" --clips "$2" \
      --frames "$frames" --threads 1 --keys raw --json 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,)")
  done
  echo $(( (total[1] - total[0]) / 2000 ))
}

printf '| model | clips | joints | ns / character-frame (1 / 100 characters) | ns / joint | instructions / character-frame |\n'
printf '|---|---|---|---|---|---|\n'
for spec in "assets/Fox/Fox.glb Walk,Run" "assets/PabLocomotion/locomotions.fbx walk,run" \
            "assets/RobotExpressive/RobotExpressive.glb Walking,Running"; do
  set -- $spec
  joints=$("$sinew" bench "$1" --clips "$2" --frames 1 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["joints"])')
  one=$(median_ns "$1" "$2" 1)
  hundred=$(median_ns "$1" "$2" 100)
  ins=$(command -v valgrind >/dev/null && instructions "$1" "$2" || echo "n/a")
  printf '| %s | %s | %s | %s / %s | %s | %s |\n' "$(basename "$1")" "$2" "$joints" "$one" "$hundred" \
    "$(python3 -c "print(f'{$one/$joints:.1f}')")" "$ins"
done
if [[ -x $build/bench/runtime_bench ]]; then
  echo
  "$build/bench/runtime_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median|Benchmark"
fi
