#!/usr/bin/env bash
# Fuzzes the config reader and validator (fuzz/config_fuzzer.cpp) for
# SECONDS (default 60) from the corpus in fuzz/corpus/config. A crash, hang
# (10 s per input), sanitizer report or contract violation fails the script;
# the input is saved in $BUILD_DIR/fuzz-artifacts/ (add it to the corpus once
# fixed). New inputs go to a scratch corpus in the build folder, not the repo.
# Uses the build folder of scripts/run_sanitize.sh (configured here if absent).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-60}
BUILD_DIR=${RLVSIM_SANITIZE_BUILD_DIR:-build-sanitize}
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DRLVSIM_SANITIZE=ON -DRLVSIM_FUZZ=ON >/dev/null
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" --target config_fuzzer
corpus="$BUILD_DIR/fuzz-corpus"
artifacts="$BUILD_DIR/fuzz-artifacts"
mkdir -p "$corpus" "$artifacts"
cp -n fuzz/corpus/config/* "$corpus"/
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
echo "run_fuzz: config_fuzzer for ${SECONDS_TO_RUN} s"
"$BUILD_DIR/config_fuzzer" -max_total_time="$SECONDS_TO_RUN" -timeout=10 -rss_limit_mb=2048 \
  -dict=fuzz/config.dict -artifact_prefix="$artifacts/" -print_final_stats=1 "$corpus" \
  2>"$BUILD_DIR/fuzz.log" || { tail -n 60 "$BUILD_DIR/fuzz.log"; echo "run_fuzz: FINDING, input in $artifacts/"; exit 1; }
grep -E "^(Done|stat::number_of_executed_units|stat::average_exec_per_sec)" "$BUILD_DIR/fuzz.log" || true
echo "run_fuzz: no finding"
