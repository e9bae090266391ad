#!/usr/bin/env bash
# The main job on the built-in default: unit cube, thesis 2D-analogue metric (k = 10).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out}"
MF="${METRICFIELDS_BUILD_DIR:-build}/bin/metricfields"
mkdir -p "$OUT"
"$MF" mesh --box 0 0 0 1 1 1 --max-volume 0.001 -o "$OUT/cube.vtu"
"$MF" metric "$OUT/cube.vtu" --preset layers2d --k 10 -o "$OUT/cube-metric.vtu"
"$MF" connection "$OUT/cube-metric.vtu" --scheme thesis -o "$OUT/cube-connection.vtu"
