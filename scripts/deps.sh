#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs every Debian package OFS needs, only when something is missing (quick when all are
# present). Works as root or through sudo. Later layers add to PACKAGES, never install by hand.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqscintilla2-qt6-dev libqcustomplot-dev
  libglm-dev libassimp-dev libbullet-dev nlohmann-json3-dev libbenchmark-dev libcli11-dev
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev clang-format
  lua5.4
  libswe-dev swe-basic-data # engine/sky: the Swiss Ephemeris (DE431) and its data files, 1800-2399
  python3-scipy # tests/engine/sky/dop853_check.py: the sky integrated another way
  luajit # scripts/bench_vm.sh: the VM's speed against luajit -joff's interpreter
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

echo "deps: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "deps: run as root or install sudo" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
