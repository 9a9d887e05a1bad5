#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz-preset build for SECONDS each and prints, per target,
# the executions, executions per second and the crashes found (files in CRASHES/<target>/).
#   tools/fuzz.sh BUILD_DIR SECONDS          explore: fork mode, keeps going after a crash / hang / OOM
#   tools/fuzz.sh BUILD_DIR SECONDS --ci     CI: seed 1, a fixed number of executions per target
#                                            (capped at SECONDS x 4); stops at the first crash and
#                                            exits non-zero
# SINEW_FUZZ_TARGETS="gltf bvh" limits the run to those targets. Seed corpora: BUILD_DIR/corpus/<target>/ (tools/fuzz_corpus.py, rebuilt on every run; libFuzzer
# adds the inputs it finds there).
set -euo pipefail
build=$1
seconds=$2
mode=${3:-explore}
root=$(cd "$(dirname "$0")/.." && pwd)

# target  max_len  dictionary (fuzz/NAME.dict, or -)  executions in --ci mode (about 25 s each
# on the 2-core machine: the Assimp targets fork a child per input and import twice)
targets=(
  "gltf       65536    gltf        40000"
  "glb        204800   gltf        10000"
  "fbx        262144   -           4000"
  "collada    131072   collada     4000"
  "bvh        65536    bvh         3000"
  "obj        16384    -           1500"
  "native     65536    -           40000"
  "graph      16384    graph       300000"
  "script     4096     graph       400000"
  "expression 512      expression  800000"
)

python3 "$root/tools/fuzz_corpus.py" "$build/corpus" >/dev/null
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
failed=0
printf '%-11s %12s %9s %8s  %s\n' target execs exec/s crashes "crash files"
for line in "${targets[@]}"; do
  read -r name max_len dict ci_runs <<<"$line"
  [[ -n "${SINEW_FUZZ_TARGETS:-}" && " $SINEW_FUZZ_TARGETS " != *" $name "* ]] && continue
  exe="$build/fuzz/fuzz_$name"
  [[ -x "$exe" ]] || { echo "fuzz: $exe is not built" >&2; exit 1; }
  crashes="$build/crashes/$name"
  mkdir -p "$crashes"
  args=(-max_len="$max_len" -rss_limit_mb=2048 -timeout=10 -max_total_time="$seconds"
        -artifact_prefix="$crashes/" -print_final_stats=1)
  [[ "$dict" != - ]] && args+=(-dict="$root/fuzz/$dict.dict")
  before=$(find "$crashes" -type f | wc -l)
  log="$build/crashes/$name.log"
  status=0
  if [[ "$mode" == --ci ]]; then
    # Reproducible: a fixed seed and a fixed number of executions, so CI replays exactly the
    # inputs a developer's run of the same command tried (SECONDS x 4 caps a slow machine's run,
    # which then stops on a prefix of the same sequence). The seed corpus is read only here;
    # what libFuzzer finds goes to a scratch directory.
    args=("${args[@]/#-max_total_time=*/-max_total_time=$((seconds * 4))}" -seed=1 -runs="$ci_runs")
    scratch=$(mktemp -d)
    "$exe" "${args[@]}" "$scratch" "$build/corpus/$name" >"$log" 2>&1 || status=$?
    rm -rf "$scratch"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  else
    "$exe" "${args[@]}" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      "$build/corpus/$name" >"$log" 2>&1 || status=$?
    # Fork mode's progress lines: "#EXECS: cov: .. exec/s N oom/timeout/crash: a/b/c time: Ts ..."
    last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1 || true)
    execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
    rate=$(sed -E 's/.*exec\/s:? ([0-9]+).*/\1/' <<<"$last")
  fi
  after=$(find "$crashes" -type f | wc -l)
  found=$((after - before))
  # A crash on an input already saved (a seed from the regression corpus) adds no file.
  [[ "$mode" == --ci ]] && (( status != 0 && found == 0 )) && found=1
  printf '%-11s %12s %9s %8s  %s\n' "$name" "${execs:-?}" "${rate:-?}" "$found" \
    "$( ((found)) && echo "$crashes/ (log: $log)" || true)"
  if [[ "$mode" == --ci ]] && (( status != 0 || found != 0 )); then
    failed=1
    grep -m1 -A12 -E '^==[0-9]+==ERROR|^SUMMARY|deadly signal|out-of-memory|timeout after' "$log" >&2 || tail -20 "$log" >&2
  fi
done
exit "$failed"
