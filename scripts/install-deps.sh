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
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
