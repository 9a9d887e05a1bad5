#!/bin/sh
# Instructions per character-frame (callgrind: inclusive Instance::update + Instance::evaluate per
# call) of foot_locks_bench's benchmarks, and the ratio of each to the locomotion machine alone at
# the same speed: issue 21 item 7's cost goal for the warped chain (<= 1.5x). The benchmark's
# 120 set-up frames count in the averages, the same for every graph. Usage:
#   bench/chain_cost.sh [build/dev/bench/foot_locks_bench]
set -eu
bin=${1:-build/dev/bench/foot_locks_bench}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
per_frame() {
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" --benchmark_filter="$1\$" \
    --benchmark_min_time=0.05 >/dev/null 2>&1
  python3 "$(dirname "$0")/callgrind_calls.py" "$out/cg" 'sinew::graph::Instance::update(' \
    'sinew::graph::Instance::evaluate(' | awk -F'Ir/call=' '{s += $2} END {printf "%.0f", s}'
}
for speed in 2 4; do
  machine=$(per_frame "BM_BlendSpaceMachine/$speed")
  echo "BM_BlendSpaceMachine/$speed $machine Ir/frame"
  for graph in BM_FootLocks BM_WarpedChain; do
    ir=$(per_frame "$graph/$speed")
    echo "$graph/$speed $ir Ir/frame $(awk -v a="$ir" -v b="$machine" 'BEGIN {printf "%.3fx", a / b}') the machine"
  done
done
