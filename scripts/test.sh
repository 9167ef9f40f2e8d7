#!/usr/bin/env bash
# README command 2: install dependencies, build, run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest -j "${JOBS:-$(nproc)}" --output-on-failure --timeout 900
