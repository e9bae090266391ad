#!/usr/bin/env bash
# Installs the Debian 12 packages MetricFields needs (idempotent). Run as root or with sudo.
# ParaView's -dev package does not declare the -dev packages of its VTK's dependencies; they are
# listed here because its CMake configuration fails without them. clang and its runtime libraries
# (libFuzzer, ASan; only recommended by clang, so named) build the fuzz targets (scripts/fuzz.sh).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
packages=(
  paraview-dev python3-paraview python3-numpy cmake ninja-build g++ pkg-config
  libgtest-dev libeigen3-dev libtet1.5-dev xvfb xauth clang-format
  clang libclang-rt-14-dev
  libopenmpi-dev libdouble-conversion-dev libx11-dev libxt-dev libpng-dev libutfcpp-dev
  liblzma-dev liblz4-dev libglew-dev libgl-dev libjpeg-dev libtiff-dev libfreetype-dev
  libexpat1-dev
)
if [ "${METRICFIELDS_WITH_CGAL:-0}" = 1 ]; then packages+=(libcgal-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
