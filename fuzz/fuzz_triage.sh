#!/usr/bin/env bash
# Replays every file in BUILD_DIR/crashes/<target>/ through its target and prints one line each:
# the file, the sanitizer's summary, the top stack frame outside the sanitizers and the C/C++
# runtime (Debian's Assimp has no symbols: module+offset) and the first frame in Sinew's code.
#   fuzz/fuzz_triage.sh build/fuzz
set -uo pipefail
build=$1
root=$(cd "$(dirname "$0")/.." && pwd)
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0"
for dir in "$build"/crashes/*/; do
  name=$(basename "$dir")
  for file in "$dir"*; do
    [[ -f "$file" ]] || continue
    out=$(timeout 60 "$build/fuzz/fuzz_$name" -rss_limit_mb=2048 -timeout=10 "$file" 2>&1)
    summary=$(grep -m1 -E '^SUMMARY|broken promise|what\(\):|ERROR: libFuzzer: (timeout|out-of-memory)' <<<"$out" | cut -c1-150)
    frames=$(grep -E '^ +#[0-9]+ ' <<<"$out" | grep -v -E 'sanitizer|libFuzzer|fuzzer::|libc\.so|libstdc\+\+|__cxa|abort|raise|pthread_kill|operator new|malloc' \
             | sed -E 's/^ +#[0-9]+ 0x[0-9a-f]+ (in )?//; s/ ?\(BuildId.*//; s/\(([^)]*\.so[.0-9]*)\+/(\1+/')
    top=$(head -1 <<<"$frames" | cut -c1-150)
    ours=$(grep -m1 -E "(/\.\./\.\./|$root/)(src|include)/" <<<"$frames" | sed -E "s/\(std::.*\) \//(...) \//" | cut -c1-170)
    printf '%s\n    %s\n    top: %s\n    sinew: %s\n' "$file" "${summary:-no crash on replay}" "${top:-?}" "${ours:-?}"
  done
done
