#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz-preset build for SECONDS each and prints, per target,
# the executions, executions per second and the crashes found (files in CRASHES/<target>/).
#   fuzz/fuzz.sh BUILD_DIR SECONDS          explore: fork mode, keeps going after a crash / hang / OOM
#   fuzz/fuzz.sh BUILD_DIR SECONDS --ci     CI: seed 1, a fixed number of executions per target
#                                            (capped at SECONDS x 4); stops at the first crash and
#                                            exits non-zero
# SINEW_FUZZ_TARGETS="gltf bvh" limits the run to those targets. Seed corpora: BUILD_DIR/corpus/<target>/ (fuzz/fuzz_corpus.py, rebuilt on every run; libFuzzer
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
  "cli_options    4096   -   1000000"
  "gltf_images    65536  -   100000"
  "graph_numbers  4096   -   200000"
  "native_numbers 4096   -   150000"
)

# CI mode starts from the seed corpus alone (a fresh directory), so that a developer's run and a
# fresh machine's run begin from the same inputs; explore mode keeps what earlier runs found.
corpus="$build/corpus"
if [[ "$mode" == --ci ]]; then
  corpus="$build/ci-corpus"
  rm -rf "$corpus"
fi
python3 "$root/fuzz/fuzz_corpus.py" "$corpus" >/dev/null
# The extension each target writes its input with (fuzz/fuzz_NAME.cpp), for replaying artifacts.
declare -A extension=([gltf]=gltf [glb]=glb [fbx]=fbx [collada]=dae [bvh]=bvh [obj]=obj)
sinew_exe="$build/apps/sinew/sinew"

# Contained crashes: the Assimp targets import in a forked child first (src/import/assimp/assimp_sandbox.cpp).
# When Assimp crashes there, libFuzzer's handlers, inherited by the child, save the input as a
# crash file, while the fuzzing process itself carries on: the crash was contained and the import
# failed with an error, as designed. Such a file is replayed through this build's `sinew inspect`,
# which must exit with status 1 and the "Assimp crashed" error; anything else is a failure.
# replay_contained TARGET FILE -> 0 if contained
replay_contained() {
  local ext=${extension[$1]:-}
  [[ -n "$ext" && -x "$sinew_exe" ]] || return 1
  local copy out rc=0
  copy=$(mktemp --suffix=".$ext")
  cp "$2" "$copy"
  out=$(timeout 120 "$sinew_exe" inspect "$copy" 2>&1 >/dev/null) || rc=$?
  rm -f "$copy"
  if (( rc == 1 )) && [[ "$out" == *"Assimp crashed"* && "$out" != *"==ERROR"* ]]; then
    echo "  contained: $(basename "$2"): ${out#*: }"
    return 0
  fi
  echo "  NOT contained: $(basename "$2"): sinew inspect exited $rc: $out" >&2
  return 1
}
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
failed=0
printf '%-11s %12s %9s %8s  %s\n' target execs exec/s crashes "crash files"
for line in "${targets[@]}"; do
  read -r name max_len dict ci_runs <<<"$line"
  [[ -n "${SINEW_FUZZ_TARGETS:-}" && " $SINEW_FUZZ_TARGETS " != *" $name "* ]] && continue
  exe="$build/fuzz/fuzz_$name"
  [[ -x "$exe" ]] || { echo "fuzz: $exe is not built" >&2; exit 1; }
  crashes="$build/crashes/$name"
  mkdir -p "$crashes" "$corpus/$name"  # a target without seeds in fuzz_corpus.py starts empty
  args=(-max_len="$max_len" -rss_limit_mb=2048 -timeout=10 -max_total_time="$seconds"
        -artifact_prefix="$crashes/" -print_final_stats=1)
  [[ "$dict" != - ]] && args+=(-dict="$root/fuzz/$dict.dict")
  before=$(find "$crashes" -type f | wc -l)
  log="$build/crashes/$name.log"
  touch "$log.start"
  status=0
  if [[ "$mode" == --ci ]]; then
    # Repeatable: a fixed seed, a fixed number of executions and the fresh seed corpus, so CI
    # tries the inputs a developer's run of the same command tried (SECONDS x 4 caps a slow
    # machine's run, which then stops on a prefix of the same sequence). Not exactly, for the
    # Assimp targets: an input that runs into the child's time limit on one machine and not on
    # another changes the coverage, and the sequences part from there. What libFuzzer finds goes
    # to a scratch directory.
    args=("${args[@]/#-max_total_time=*/-max_total_time=$((seconds * 4))}" -seed=1 -runs="$ci_runs")
    scratch=$(mktemp -d)
    "$exe" "${args[@]}" "$scratch" "$corpus/$name" >"$log" 2>&1 || status=$?
    rm -rf "$scratch"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  else
    "$exe" "${args[@]}" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      "$corpus/$name" >"$log" 2>&1 || status=$?
    # Fork mode's progress lines: "#EXECS: cov: .. exec/s N oom/timeout/crash: a/b/c time: Ts ..."
    last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1 || true)
    execs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
    rate=$(sed -E 's/.*exec\/s:? ([0-9]+).*/\1/' <<<"$last")
  fi
  after=$(find "$crashes" -type f | wc -l)
  found=$((after - before))
  contained=0
  if [[ "$mode" == --ci ]] && (( status == 0 && found > 0 )); then
    while read -r file; do
      if replay_contained "$name" "$file"; then
        contained=$((contained + 1))
        mkdir -p "$crashes/contained"
        mv "$file" "$crashes/contained/"
      fi
    done < <(find "$crashes" -maxdepth 1 -type f -newer "$log.start")
    found=$((found - contained))
  fi
  # A crash on an input already saved (a seed from the regression corpus) adds no file.
  [[ "$mode" == --ci ]] && (( status != 0 && found == 0 )) && found=1
  printf '%-11s %12s %9s %8s  %s\n' "$name" "${execs:-?}" "${rate:-?}" "$found" \
    "$( ((found)) && echo "$crashes/ (log: $log)" || true)$( ((contained)) && echo "($contained contained in the Assimp child: $crashes/contained/)" || true)"
  if [[ "$mode" == --ci ]] && (( status != 0 || found != 0 )); then
    failed=1
    grep -m1 -A12 -E '^==[0-9]+==ERROR|^SUMMARY|deadly signal|out-of-memory|timeout after' "$log" >&2 || tail -20 "$log" >&2
  fi
done
exit "$failed"
