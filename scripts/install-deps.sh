#!/usr/bin/env bash
# Installs every Debian 12 package footfall needs to build, test, benchmark and
# bind. Idempotent: packages already present are left alone.
set -euo pipefail

packages=(
  build-essential cmake g++ git pkg-config
  libeigen3-dev libcgal-dev libompl-dev libnlopt-dev liboctomap-dev
  nlohmann-json3-dev zlib1g-dev libcairo2-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-minimal python3-pytest python3-numpy python3-matplotlib
  python3-venv python3-pip python3-setuptools python3-wheel
  ompl-demos clang-format clang-tidy clang libclang-rt-14-dev
  slurm-wlm munge doxygen
  chromium
)
# Node and npm for the 3-D viewer (bindings/viewer): Debian's only where none is
# installed, since Debian's npm conflicts with a Node that brings its own.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-deps: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The viewer's npm packages (three, and puppeteer-core for its test), as pinned
# by bindings/viewer/package-lock.json; skipped when node_modules was installed
# from exactly that lockfile (its checksum is kept there after npm ci).
viewer="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/bindings/viewer"
lock_sum="$(sha256sum "$viewer/package-lock.json" | cut -d' ' -f1)"
if [ "$(cat "$viewer/node_modules/.lockfile.sha256" 2>/dev/null)" = "$lock_sum" ]; then
  echo "install-deps: bindings/viewer/node_modules matches its lockfile"
else
  echo "install-deps: npm ci in bindings/viewer"
  (cd "$viewer" && npm ci --no-audit --no-fund)
  echo "$lock_sum" > "$viewer/node_modules/.lockfile.sha256"
fi
