#!/usr/bin/env bash
# ASan + UBSan build of the VTK-free kernel and its unit tests (METRICFIELDS_KERNEL_ONLY).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_SANITIZE_DIR:-build-sanitize}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMETRICFIELDS_KERNEL_ONLY=ON \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$BUILD_DIR" -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -L core
