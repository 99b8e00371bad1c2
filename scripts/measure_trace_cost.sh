#!/usr/bin/env bash
# What the trace sites cost when nobody asks for a trace: the same Google benchmarks timed in the
# normal Release build and in one built with -DCGW_COMPILE_OUT_TRACES=ON (every tracing() test
# a constant false, so the compiler removes the sites), alternating the two binaries ROUNDS
# times so that the machine's drift hits both alike. Prints, per benchmark, the median time of
# each and the ratio (with checks / compiled out). `gl` and `zbuffer` (whose untraced loop has
# no trace test in it) are controls: their ratio is the noise.
#   scripts/measure_trace_cost.sh [ROUNDS] [FILTER]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-5}"
filter="${2:-^(default|soup-1000-dc10)/}"
cmake --preset release -G Ninja > /dev/null
cmake --build build --target cgw_benchmarks
cmake -S . -B build-notrace -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGW_COMPILE_OUT_TRACES=ON > /dev/null
cmake --build build-notrace --target cgw_benchmarks
out="$(mktemp -d)"
for r in $(seq "$rounds"); do
  # ABBA: the binary that runs second in a round is slower on this machine, so the order flips.
  order="build build-notrace"
  [ $((r % 2)) -eq 0 ] && order="build-notrace build"
  for b in $order; do
    "$b/bin/cgw_benchmarks" --benchmark_filter="$filter" --benchmark_min_time=0.3 \
      --benchmark_format=json > "$out/$b-$r.json" 2>/dev/null
  done
done
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
times = {}
for b in ("build", "build-notrace"):
    for r in range(1, rounds + 1):
        for bm in json.load(open(f"{out}/{b}-{r}.json"))["benchmarks"]:
            times.setdefault(bm["name"], {}).setdefault(b, []).append(bm["real_time"])
print(f"{'benchmark':44} {'checks ms':>10} {'none ms':>10} {'ratio':>7}")
for name, t in times.items():
    a, c = statistics.median(t["build"]), statistics.median(t["build-notrace"])
    print(f"{name:44} {a:10.3f} {c:10.3f} {a / c:7.3f}")
PY
rm -rf "$out"
