#!/usr/bin/env bash
# Longer runs of the mutation fuzzer (tests/fuzz/fuzz_test.cc) than CI's: CASES per format (default
# 200000) from SEED (default 1), in the ASan+UBSan build of the parsers (test_sanitized) when
# it builds, else in the plain test_fuzz. Any crash, hang, sanitizer report or broken guarantee
# fails and names the saved input.
#   scripts/fuzz.sh [CASES] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-200000} seed=${2:-1}
[[ $cases =~ ^[1-9][0-9]*$ && $seed =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [CASES] [SEED]" >&2; exit 2; }
build=${LIBMATCH_BUILD:-build}
[[ -d $build ]] || bash scripts/build.sh
target=test_sanitized
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target "$target" > /dev/null 2>&1 || target=test_fuzz
[[ $target == test_fuzz ]] && cmake --build "$build" -j "${JOBS:-$(nproc)}" --target test_fuzz > /dev/null
echo "fuzz: $cases cases per format, seed $seed, $target"
cd "$build"
LIBMATCH_FUZZ_CASES=$cases LIBMATCH_FUZZ_SEED=$seed ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  UBSAN_OPTIONS=print_stacktrace=1 "bin/$target" --gtest_filter='Fuzz.*' | grep -E '^fuzz |FAILED|Failure|PASSED|error'
