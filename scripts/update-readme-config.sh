#!/usr/bin/env bash
# Refreshes README.md's configuration reference from `match --help` (a test checks they agree).
set -euo pipefail
cd "$(dirname "$0")/.."
${LIBMATCH_BUILD:-build}/bin/match --help | sed -n '/^Configuration fields/,$p' > /tmp/libmatch-config-ref.txt
python3 - <<'PY'
import re
readme = open("README.md").read()
ref = open("/tmp/libmatch-config-ref.txt").read().rstrip("\n")
start = readme.index("Configuration fields")
end = readme.index("```", start)
open("README.md", "w").write(readme[:start] + ref + "\n" + readme[end:])
PY
