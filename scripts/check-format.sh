#!/usr/bin/env bash
# Checks that every C++ source follows .clang-format (run by scripts/test.sh). To fix: the same
# file list through `clang-format -i`.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(find libmatch apps tests benchmarks python -name '*.cc' -o -name '*.h' | sort)
if ! out=$(clang-format --dry-run --Werror "${files[@]}" 2>&1); then
  echo "$out" | grep -E '^[^ ].*: (error|warning)' | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'
  echo "check-format: run clang-format -i on the files above (style: .clang-format)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
