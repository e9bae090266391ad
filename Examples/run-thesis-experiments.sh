#!/usr/bin/env bash
# All the thesis's experiments (MATH.md section 7) and one non-convex mesh, each one command of
# the C++ example; data and pictures go to the folder given (default results/).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-results}"
EX="${METRICFIELDS_BUILD_DIR:-build}/bin/mfExampleThesis"
mkdir -p "$OUT"
"$EX" --experiment constant --depth 4 --out "$OUT"
"$EX" --experiment layers2d --k 10 --depth 4 --out "$OUT"
"$EX" --experiment layers2d --k 4 --depth 4 --out "$OUT"
for d in 3 4 5; do "$EX" --experiment layers-iso --k 10 --depth "$d" --out "$OUT"; done
"$EX" --experiment radial --k 10 --depth 5 --out "$OUT"
"$EX" --experiment constant --mesh Testing/Data/octopus-low.mesh --depth 4 --out "$OUT"
