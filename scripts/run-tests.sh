#!/usr/bin/env bash
# Set-up command (2): install what footfall needs, build it with warnings as
# errors, and run every test (GoogleTest suites, the CLI tests and the README
# example) with ctest — first in Release, then again under AddressSanitizer +
# UndefinedBehaviorSanitizer, and finally runs each libFuzzer target for
# FOOTFALL_FUZZ_SECONDS (default 10) from its seed corpus.
# FOOTFALL_SKIP_SANITIZERS=1 skips the second pass, FOOTFALL_SKIP_FUZZ=1 the third.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci -j2
ctest --preset ci
if [ "${FOOTFALL_SKIP_SANITIZERS:-0}" != 1 ]; then
  cmake --preset asan
  cmake --build --preset asan -j2
  ctest --preset asan
fi
if [ "${FOOTFALL_SKIP_FUZZ:-0}" != 1 ]; then
  bash scripts/run-fuzzers.sh "${FOOTFALL_FUZZ_SECONDS:-10}"
fi
