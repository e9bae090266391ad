#!/bin/bash
# The frame field under a designed metric, harmonic vs low-curvature: boundary-fine,
# interior-coarse designs on two shared meshes, then coefficients, frames and the singular graph.
# Prints each stage's summary line; the numbers go into docs/metric-design.md.
#   scripts/metric-design-study.sh [BUILD_DIR] [DEPTH]
set -euo pipefail
BUILD=${1:-build}
DEPTH=${2:-4}
M="$BUILD/bin/metricfields --quiet"
DATA=$(dirname "$0")/../Testing/Data
OUT=${OUT:-/tmp/metric-design-study}
mkdir -p "$OUT"
# mesh  boundary-size  interior-size  transition-length (about a fifth of the part's size)
while read -r mesh hb hi l; do
  for design in harmonic low-curvature; do
    base="$OUT/$mesh-$design"
    echo "== $mesh, $design design, depth $DEPTH"
    $BUILD/bin/metricfields metric "$DATA/$mesh.mesh" --design $design --boundary-size $hb \
      --interior-size $hi --transition-length $l --curvature -o "$base-metric.vtu" | tail -1
    $M coefficients "$base-metric.vtu" --depth $DEPTH -o "$base-coefficients.vti"
    $BUILD/bin/metricfields frames "$base-coefficients.vti" --mesh "$base-metric.vtu" \
      -o "$base-frames.vti" | tail -1
    $BUILD/bin/metricfields singularities "$base-frames.vti" -o "$base-singularities.vtp" | tail -2
  done
done <<'TABLE'
sphere_r0.12 0.05 0.3 0.2
bunny 0.004 0.03 0.02
TABLE
