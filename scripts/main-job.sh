#!/usr/bin/env bash
# The main job on the built-in default: the whole pipeline on the unit cube with the thesis's
# 2D-analogue metric (k = 10) at depth 4 (32^3 voxels): mesh, metric, rotation coefficients,
# frame field and singular curves, written to OUT (mesh.vtu, coefficients.vti, frames.vti,
# singularities.vtp) with a one-line summary.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out}"
MF="${METRICFIELDS_BUILD_DIR:-build}/bin/metricfields"
mkdir -p "$OUT"
"$MF" run --box 0 0 0 1 1 1 --preset layers2d --k 10 --depth 4 -o "$OUT"
