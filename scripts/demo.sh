#!/usr/bin/env bash
# README command 1: install dependencies, build, and match the bundled example pair
# (spot -> its deformed, remeshed copy). Results land in out/example/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/bin/mesh-info data/example/spot.obj data/example/spot_deformed.obj
build/bin/match --config configs/example.yaml --output out/example
echo
echo "demo: results in $(pwd)/out/example/ (maps, deformed meshes, log, summary.json)"
