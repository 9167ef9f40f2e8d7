#!/usr/bin/env bash
# README command 2: install dependencies, check formatting, build, run the whole test suite with ctest.
#   scripts/test.sh              Release build in build/, every test (CI)
#   scripts/test.sh --sanitize   ASan+UBSan build of everything in build-sanitize/, every unit
#                                test (opt-in, not CI: ~20 min of tests; see BENCHMARKS.md)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [[ ${1-} == --sanitize ]]; then
  JOBS=${JOBS:-$(nproc)}
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIBMATCH_SANITIZE=ON \
        -DLIBMATCH_BUILD_BENCHMARKS=OFF > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
  cmake --build build-sanitize -j "$JOBS" >> build-sanitize.log 2>&1 || { tail -n 60 build-sanitize.log; exit 1; }
  cd build-sanitize
  # The installed-package test rebuilds the library unsanitized; it adds nothing here.
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest -j "$JOBS" --output-on-failure --timeout 1800 -E install_consumer
  exit
fi
[[ $# -eq 0 ]] || { echo "usage: scripts/test.sh [--sanitize]" >&2; exit 2; }
bash scripts/check-format.sh
bash scripts/build.sh
cd build
ctest -j "${JOBS:-$(nproc)}" --output-on-failure --timeout 900
