#!/usr/bin/env bash
# Configures and builds MetricFields (Release, against ParaView 5.11's VTK) into build/ and
# installs it into install/. Extra arguments go to the CMake configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_BUILD_DIR:-build}"
JOBS="${METRICFIELDS_JOBS:-$(nproc)}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$PWD/install" "$@"
cmake --build "$BUILD_DIR" -j "$JOBS"
cmake --install "$BUILD_DIR" > /dev/null
