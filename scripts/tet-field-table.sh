#!/bin/bash
# The singular edges of MetricFields's frame field on the tets of any .mesh, counted the way
# tet-based frame-field tools count them, as a Markdown table (docs/real-parts.md):
#   run MESH --preset constant --depth D, export --perm to the same tets, then
#   singularities TETS.mesh --fra X.fra --perm X.perm.
# With --peer DIR, DIR/NAME.fra (another tool's per-tet field on the tets of NAME.mesh, in mesh
# order) is analysed the same way (matchings: the nearest of the 24 rotations).
#
#   scripts/tet-field-table.sh [--build DIR] [--depths "4 5"] [--peer DIR] [--out DIR]
#                              [--run-args "ARGS"] [--export-args "ARGS"] MESH...
# (--run-args: more options for `run`, e.g. "--stretched" for the grids before cubic voxels;
# with "--voxel-size H" there, --depth is not passed and one row per mesh is written.
# --export-args: more options for `export`, e.g. "--sampled-boundary".)
#
# Columns: singular edges; curves; summed length of the singular edges; share of the singular
# edges that hug the boundary (touch it, or their midpoint is closer to it than their length);
# boundary ends of the curves, and per unit of singular edge length; wall time of `run`; boundary
# alignment of the exported field (area-weighted mean and 90th percentile of the angle between a
# boundary face and the nearest plane of two of its tet's frame vectors, scripts/singular-curve-places.py
# alignment).
set -euo pipefail
BUILD=build
DEPTHS="4 5"
PEER=""
RUNARGS=""
EXPORTARGS=""
OUT=${TMPDIR:-/tmp}/tet-field-table
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --depths) DEPTHS=$2; shift 2 ;;
    --peer) PEER=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --run-args) RUNARGS=$2; shift 2 ;;
    --export-args) EXPORTARGS=$2; shift 2 ;;
    -h|--help) sed -n "2,20p" "$0"; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "usage: $0 [--build DIR] [--depths \"4 5\"] [--peer DIR] MESH..." >&2; exit 2; }
M="$BUILD/bin/metricfields"
[ -x "$M" ] || { echo "no $M (build first, or give --build DIR)" >&2; exit 2; }
mkdir -p "$OUT"

# The summary line of `singularities` on tets -> the table's cells.
row() { # NAME TOOL SUMMARY SECONDS ALIGNMENT
  local name=$1 tool=$2 line=$3 seconds=$4 alignment=$5
  local curves ends edges length hugging share perlength
  curves=$(sed -E 's/.*singularities: ([0-9]+) singular curves.*/\1/' <<<"$line")
  ends=$(sed -E 's/.* ([0-9]+) boundary ends,.*/\1/' <<<"$line")
  edges=$(sed -E 's/.*; ([0-9]+) singular edges of length.*/\1/' <<<"$line")
  length=$(sed -E 's/.* singular edges of length ([0-9.e+-]+),.*/\1/' <<<"$line")
  share=$(sed -E 's/.*, ([0-9]+) % hugging the boundary.*/\1/' <<<"$line")
  hugging=$(sed -E 's/.*% hugging the boundary \(([0-9]+)\).*/\1/' <<<"$line")
  perlength=$(sed -E 's/.*\), ([0-9.e+-]+) boundary ends per unit.*/\1/' <<<"$line")
  printf '| %s | %s | %s | %s | %.3g | %s %% (%s) | %s | %.3g | %s | %s |\n' \
    "$name" "$tool" "$edges" "$curves" "$length" "$share" "$hugging" "$ends" "$perlength" "$seconds" \
    "$alignment"
}

now() { date +%s.%N; }

ALIGN="/usr/bin/python3 $(dirname "$0")/singular-curve-places.py alignment --row"
echo "| mesh | field | singular edges | curves | length | hugging | boundary ends | ends per length | run time | boundary alignment (mean / 90 %, deg) |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for mesh in "$@"; do
  name=$(basename "$mesh"); name=${name%.*}
  depths=$DEPTHS
  [[ $RUNARGS == *--voxel-size* ]] && depths=h
  # run --adaptive writes no coefficients.vti and refuses --no-intermediates.
  intermediates=(--no-intermediates)
  [[ " $RUNARGS " == *" --adaptive "* ]] && intermediates=()
  for d in $depths; do
    base="$OUT/$name-d$d"
    depth=(--depth "$d")
    [ "$d" = h ] && depth=()
    t0=$(now)
    # shellcheck disable=SC2086 # RUNARGS is a list of options
    "$M" run "$mesh" --preset constant "${depth[@]}" $RUNARGS "${intermediates[@]}" -o "$base" --quiet
    t1=$(now)
    # shellcheck disable=SC2086 # EXPORTARGS is a list of options
    "$M" export "$base/frames.vti" "$base/mesh.vtu" --perm $EXPORTARGS -o "$base.fra" --quiet
    line=$("$M" singularities "$base.mesh" --fra "$base.fra" --perm "$base.perm" \
      -o "$base-tets.vtp")
    row "$name" "MetricFields${depth:+ d$d}${RUNARGS:+ $RUNARGS}${EXPORTARGS:+, export $EXPORTARGS}" "$line" \
      "$(awk "BEGIN { printf \"%.2f s\", $t1 - $t0 }")" "$($ALIGN "$base.mesh" "$base.fra")"
  done
  if [ -n "$PEER" ] && [ -f "$PEER/$name.fra" ]; then
    line=$("$M" singularities "$mesh" --fra "$PEER/$name.fra" -o "$OUT/$name-peer-tets.vtp")
    row "$name" "peer" "$line" "-" "$($ALIGN "$mesh" "$PEER/$name.fra")"
  fi
done
