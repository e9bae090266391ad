#!/bin/bash
# One choice of `run` options measured over five grids, because one grid can mislead (a 0.4 %
# change of the voxel size moves the bunny's curve count by up to 10; docs/sharp-features.md):
# scripts/tet-field-table.sh at depth D and at the voxel sizes 0.994, 0.998, 1.002, 1.006 H0,
# its five rows and their mean.
#
#   scripts/tet-field-grids.sh [--build DIR] [--depth D] [--out DIR] MESH H0 "RUN ARGS"
# H0: the voxel size of depth D on MESH (`metricfields run MESH --preset constant --depth D
# --dry-run` prints it). Mean columns: singular edges, curves, length, hugging share, boundary
# ends, and ends over length of the means.
set -euo pipefail
BUILD=build
DEPTH=4
OUT=${TMPDIR:-/tmp}/tet-field-grids
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --depth) DEPTH=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -eq 3 ] || { echo "usage: $0 [--build DIR] [--depth D] [--out DIR] MESH H0 \"RUN ARGS\"" >&2; exit 2; }
mesh=$1 h0=$2 args=$3
table=$(dirname "$0")/tet-field-table.sh
rows=$( {
  "$table" --build "$BUILD" --depths "$DEPTH" --out "$OUT" --run-args "$args" "$mesh" | tail -1
  for f in 0.994 0.998 1.002 1.006; do
    h=$(awk "BEGIN { printf \"%.8g\", $h0 * $f }")
    "$table" --build "$BUILD" --out "$OUT" --run-args "$args --voxel-size $h" "$mesh" | tail -1
  done; } )
echo "$rows"
echo "$rows" | awk -F'|' -v args="$args" -v mesh="$(basename "$mesh")" '
  { e += $4; c += $5; l += $6; split($7, s, " "); hug += s[1]; ends += $8; n++ }
  END { printf "| %s | mean of %d grids, depth %s %s | %.1f | %.1f | %.3g | %.0f %% | %.1f | %.3g |\n",
        mesh, n, d, args, e / n, c / n, l / n, hug / n, ends / n, ends / l }' d="$DEPTH"
