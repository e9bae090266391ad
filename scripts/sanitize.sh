#!/usr/bin/env bash
# ASan + UBSan build of the whole pipeline that is ours: the kernel, the VTK filters and the
# `metricfields` CLI (gcc; ParaView's VTK libraries themselves are not instrumented), running the
# kernel, filter, CLI and bad-input tests. Only the targets those tests need are built.
# Left out: the Python package and the ParaView plugin. Both are loaded by interpreters that are
# not instrumented (/usr/bin/python3, pvpython), which would need libasan preloaded into them and
# CPython's deliberate exit-time leaks suppressed; the code they would exercise is the module the
# filter tests already drive, so they would add build time, not coverage.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_SANITIZE_DIR:-build-sanitize}"
JOBS="${METRICFIELDS_JOBS:-$(nproc)}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# -O1 -g1: compiles much faster than -O2 -g (CI builds this tree from scratch), and line tables
# are all a sanitizer report needs.
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMETRICFIELDS_WRAP_PYTHON=OFF -DMETRICFIELDS_BUILD_BENCHMARKS=OFF "$@"
# The test programs of the labels run below: the kernel's test*.cxx and the filters' Test*.cxx
# (the globs of Testing/Cxx/Core and Testing/Cxx/Filters) and the CLI.
targets=(metricfields)
for f in Testing/Cxx/Core/test*.cxx Testing/Cxx/Filters/Test*.cxx; do
  targets+=("$(basename "$f" .cxx)")
done
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${targets[@]}"
# A sanitizer report exits with 86, so that a CLI test expecting exit code 1 cannot pass on it.
export ASAN_OPTIONS="detect_leaks=1:exitcode=86"
export UBSAN_OPTIONS="print_stacktrace=1:exitcode=86"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" -L '^(core|filters|cli|badinput)$'
