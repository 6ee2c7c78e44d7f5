#!/usr/bin/env bash
# Installs every Debian package skillbridge needs. Safe to re-run: a no-op when all are present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libbullet-extras-dev libeigen3-dev liburdfdom-dev libtinyxml-dev libassimp-dev
  libosmesa6-dev libcli11-dev doctest-dev nlohmann-json3-dev libstb-dev libmujoco-dev
  ffmpeg python3 python3-matplotlib pybind11-dev python3-numpy python3-pytest
  clang libclang-rt-14-dev  # libFuzzer and clang's sanitizer runtimes: scripts/fuzz.sh (CI runs it)
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: must run as root to install packages (missing: ${missing[*]})" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
