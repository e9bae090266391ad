#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs the dependencies, builds MetricFields and runs the main
# job on the built-in default (the unit cube with the thesis's 2D-analogue metric, k = 10),
# writing its results to out/ and printing a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
bash scripts/main-job.sh "${1:-out}"
