#!/usr/bin/env bash
# Set-up command (2): install what footfall needs, build it with warnings as
# errors, and run every test (GoogleTest suites and the CLI tests) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci -j2
ctest --preset ci
