#!/usr/bin/env bash
# Set-up command (1): install what footfall needs, build it (Release), and run
# the main job — the default benchmark suite (data/suites/default.json): every
# generated terrain kind at three difficulties, the real scans and the IHMC
# height maps, learned against hand-tuned scoring with W = 0 and random as
# floors. Results: the summary table on stdout; runs.csv, summary.md,
# ompl.log and the pictures in out/bench/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j2
./build/release/bin/footfall bench --suite default --out out/bench --threads 2
echo "summary: out/bench/summary.md (pictures beside it)"
