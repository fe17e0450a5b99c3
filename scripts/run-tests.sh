#!/usr/bin/env bash
# Set-up command (2): install what footfall needs, build it with warnings as
# errors, and run every test (GoogleTest suites, the CLI tests and the README
# example) with ctest — first in Release, then again under AddressSanitizer +
# UndefinedBehaviorSanitizer. FOOTFALL_SKIP_SANITIZERS=1 skips the second pass.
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
