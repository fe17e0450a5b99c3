#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each
# for a bounded time from its seed corpus in tests/fuzz/corpus/<target>/.
# New inputs go to a scratch folder, not into the repository; a crash leaves
# its input in build/fuzz/artifacts/ and fails the script.
#   bash scripts/run-fuzzers.sh [seconds per target, default 20]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
cmake --preset fuzz
cmake --build --preset fuzz -j2
mkdir -p build/fuzz/artifacts
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for target in fuzz_octree fuzz_heightmap fuzz_weights fuzz_suite fuzz_plan_request; do
  mkdir -p "$scratch/$target"
  echo "== $target: ${seconds} s"
  rc=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "build/fuzz/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$target-" \
    "$scratch/$target" "tests/fuzz/corpus/$target" > "$scratch/$target.log" 2>&1 || rc=$?
  grep -a -E "stat::number_of_executed_units|SUMMARY|ERROR" "$scratch/$target.log" || true
  if [ "$rc" -ne 0 ]; then
    tail -40 "$scratch/$target.log" >&2
    echo "$target: failed (status $rc); inputs in build/fuzz/artifacts/" >&2
    exit 1
  fi
done
