#!/bin/sh
# Instructions per call of Instance::update and Instance::evaluate (callgrind inclusive) in
# graph_bench's benchmarks for two builds, run one after the other: BEFORE and AFTER are
# graph_bench binaries (e.g. a worktree of the parent commit and this one, both built from this
# bench/graph_bench.cpp). Usage: bench/curves_cost.sh BEFORE AFTER [FILTER...]
set -eu
before=$1 after=$2
shift 2
[ $# -gt 0 ] || set -- 'BM_GraphFrame_Walking$' 'BM_GraphFrame_DemoScript$' 'BM_GraphFrame_Crossfading$' \
  'BM_GraphFrame_PunchTransition/2$' 'BM_GraphFrame_FoxBlend$'
out=$(mktemp -d)
for filter in "$@"; do
  for which in before after; do
    bin=$before
    [ "$which" = after ] && bin=$after
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" --benchmark_filter="$filter" \
      --benchmark_min_time=0.05 >/dev/null 2>&1
    # Inclusive Ir per call of Instance::update and of Instance::evaluate (a benchmark's set-up
    # updates count in update's average: the same set-up in both builds).
    python3 "$(dirname "$0")/callgrind_calls.py" "$out/cg" 'sinew::graph::Instance::update(' 'sinew::graph::Instance::evaluate(' |
      sed "s/^/$filter $which /"
  done
done
rm -rf "$out"
