#!/usr/bin/env bash
# Builds the libFuzzer targets of Testing/Fuzz (clang, ASan + UBSan, VTK-free) into build-fuzz/
# and runs each for SECONDS (first argument, default 60) from its checked-in seed corpus, two at a
# time. A crash or a violated invariant fails the run and leaves the input in
# build-fuzz/Testing/Fuzz/artifacts/. Longer runs: Testing/Fuzz/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_FUZZ_DIR:-build-fuzz}"
JOBS="${METRICFIELDS_JOBS:-$(nproc)}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DMETRICFIELDS_KERNEL_ONLY=ON \
  -DBUILD_TESTING=OFF -DMETRICFIELDS_BUILD_FUZZERS=ON -DMETRICFIELDS_FUZZ_SECONDS="${1:-60}" \
  > /dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" --target metricfields_fuzzers
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" -L fuzz
