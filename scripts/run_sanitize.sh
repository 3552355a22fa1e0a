#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (clang, -O1: a Debug -O0 ASan build runs the mission tests several times
# slower). Any report fails the test that hit it: UBSan does not recover and
# ASan aborts. The same build folder holds the libFuzzer target
# (scripts/run_fuzz.sh), so the libraries are compiled once for both.
# Run scripts/setup.sh first (it installs clang and libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${RLVSIM_SANITIZE_BUILD_DIR:-build-sanitize}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DRLVSIM_SANITIZE=ON -DRLVSIM_FUZZ=ON >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}
cd "$BUILD_DIR"
ctest --output-on-failure -j"$(nproc)"
