#!/usr/bin/env bash
# Set-up command (1): install what footfall needs, build it (Release), and run
# the main job — the report's experiment reproduced side by side with
# footfall's own (flat ground, 100 training trajectories, 5 seeds).
# Results: the table on stdout and out/report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j2
mkdir -p out
./build/release/bin/footfall train --preset seed-report --json out/report.json
echo "results written to out/report.json"
