#!/bin/bash
# The study of docs/discretisation.md in one command: benchDiscretisation (accuracy of the four
# connection schemes under refinement, their effect on the frame field, their cost), then the
# tables and plots (docs/figures/discretisation-*.png, OUT/tables.md).
#   scripts/discretisation-study.sh [BUILD_DIR] [OUT]     (extra options: BENCH_OPTIONS="...")
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-/tmp/discretisation-study}
HERE=$(dirname "$0")
mkdir -p "$OUT"
SHARED=${SHARED_DATA:-$HERE/../Testing/Data}
# shellcheck disable=SC2086
"$BUILD/bin/benchDiscretisation" --out "$OUT" --shared-data "$SHARED" ${BENCH_OPTIONS:-} |
  tee "$OUT/log.txt"
/usr/bin/python3 "$HERE/plot-discretisation.py" "$OUT" --figures "$HERE/../docs/figures"
