#!/usr/bin/env bash
# Runs each libFuzzer target of build-fuzz (preset fuzz) for SECONDS (default 60) from a seed
# corpus: the shipped scenes, tests/data and fuzz/seeds/, and every saved regression input
# (fuzz/regressions/). Prints each target's executions and the coverage it reached. A crash, a
# sanitizer report, a leak, a timeout (10 s per input) or running out of memory (2 GiB) is exit 1,
# with the input saved under build-fuzz/findings/TARGET/: add it to fuzz/regressions/TARGET/ and
# tests/fuzz_regressions_test.cpp replays it in every build from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build=build-fuzz
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

seed() {  # $1 = target, then the seed files
  local target="$1"; shift
  local dir="$build/corpus/$target"
  mkdir -p "$dir" "$build/findings/$target"
  cp -f "$@" "$dir/" 2>/dev/null || true
  [ -d "fuzz/regressions/$target" ] && cp -f fuzz/regressions/"$target"/* "$dir/" 2>/dev/null || true
}
seed scene_loader_fuzzer scenes/*.json scenes/bench/*.json tests/data/scenes/*.json
seed obj_texture_fuzzer fuzz/seeds/obj_texture/*

status=0
for target in scene_loader_fuzzer obj_texture_fuzzer; do
  dict=()
  [ "$target" = scene_loader_fuzzer ] && dict=(-dict=fuzz/scene.dict)
  log="$build/findings/$target/log.txt"
  if "$build/bin/$target" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/$target/" \
       "$build/corpus/$target" > "$log" 2>&1; then
    result=ok
  else
    result="FAILED (see $log)"
    status=1
  fi
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || echo "cov: ?")
  echo "fuzz $target: $result, $runs executions in ${seconds} s, $cov (edges, features), corpus $(ls "$build/corpus/$target" | wc -l) inputs"
  [ "$result" = ok ] || grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5
done
exit $status
