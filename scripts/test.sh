#!/usr/bin/env bash
# Builds MetricFields (if needed) and runs the whole test suite: kernel and filter unit tests,
# CLI tests, Python and ParaView tests, and rendered-image regression tests (under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_BUILD_DIR:-build}"
bash scripts/build.sh
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
