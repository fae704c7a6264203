#!/usr/bin/env bash
# Builds vm/, its tests and ofs-cli's VM commands with AddressSanitizer and UBSan, and runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
BUILD_DIR=build-sanitize
if [[ ! -f $BUILD_DIR/CMakeCache.txt ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DOFS_VM_ONLY=ON -DOFS_SANITIZE=ON \
    -DOFS_BUILD_BENCHMARKS=OFF
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)"
