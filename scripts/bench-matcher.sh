#!/usr/bin/env bash
# Times `match` on one config with several solver settings and prints a Markdown table:
# iterations, seconds per step, total time, peak memory, final energy, and the evaluation headline.
# usage: scripts/bench-matcher.sh CONFIG OUTDIR [LABEL="--set ..." ...]
# e.g.   scripts/bench-matcher.sh configs/faust_inter.yaml out/bench lm-cholesky="" lbfgs="--set solver.path=lbfgs"
set -euo pipefail
config=$1; out=$2; shift 2
mkdir -p "$out"
echo "| setting | iterations | P s | Y s | Q s | Ỹ s | matching s | total s | peak MiB | E final | geodesic mean (initial → result) | area mean | conformal median |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for spec in "$@"; do
  label=${spec%%=*}; args=${spec#*=}
  dir="$out/$label"
  # shellcheck disable=SC2086
  /usr/bin/time -v build/bin/match --config "$config" --output "$dir" --quiet $args > "$dir.stdout" 2> "$dir.time" || {
    echo "| $label | failed (see $dir.time) |"; continue; }
  peak=$(awk '/Maximum resident set size/ {printf "%.0f", $6/1024}' "$dir.time")
  /usr/bin/python3 - "$dir/summary.json" "$label" "$peak" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); label, peak = sys.argv[2], sys.argv[3]
s = d["seconds_by_step"]; ev = d.get("evaluation", {})
def g(k, e, field="mean"):
    x = ev.get(k, {}).get(e)
    return x.get(field) if isinstance(x, dict) else None
def f(x, p="%.4f"):
    return p % x if isinstance(x, (int, float)) else "–"
print(f"| {label} | {d['iterations']} | {s['p']:.1f} | {s['y']:.1f} | {s['q']:.1f} | {s['ytilde']:.1f} | "
      f"{d['seconds_matching']:.1f} | {d['seconds_total']:.1f} | {peak} | {d['final_energy']['total']:.5g} | "
      f"{f(g('initial','geodesic_error'))} → {f(g('result','geodesic_error'))} | "
      f"{f(g('initial','area_distortion'))} → {f(g('result','area_distortion'))} | "
      f"{f(g('initial','conformal_distortion','median'))} → {f(g('result','conformal_distortion','median'))} |")
PY
done
