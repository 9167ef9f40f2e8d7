#!/usr/bin/env bash
# The benchmark report in one command: every shipped manifest (FAUST_r intra, FAUST_r inter,
# SHREC'07) with the injective and the bijective model and both solver paths (solver.path=lm|lbfgs),
# then per dataset a Markdown table, cumulative curves and a picture panel per class.
#
# usage: scripts/benchmark.sh DATA_ROOT OUT [--quick] [--fast] [--jobs N] [--datasets a,b] [--methods a,b]
#   DATA_ROOT   the data the manifests name (e.g. ../shared/data)
#   OUT         results: OUT/<dataset>/<model>-<solver>/<pair>/ (match outputs; resumable),
#               OUT/<dataset>/report.md + curve_*.png + panel_<class>.png, and OUT/report.md
#   --quick     a smoke run of the whole pipeline in minutes: one FAUST_r pair of each kind and two
#               SHREC'07 pairs, 20 outer iterations (iterations.max=20, β ramp over 15)
#   --fast      the configs/fast/ variants (β ramp over 30 iterations, CG steps) instead of the
#               paper's schedule (the manifests' configs)
#   --jobs N    pairs at a time within a batch (default 1; each run then gets cores/N threads)
#   --datasets  subset of faust_intra,faust_inter,shrec07;  --methods  subset of
#               injective-lm,injective-lbfgs,bijective-lm,bijective-lbfgs (default all four), and
#               harmonic-bijective-lm etc. for the harmonic baseline (energy.model: harmonic)
# A full run takes hours on 2 cores. Rerunning the same command skips finished pairs and resumes
# interrupted ones (match-batch), so it can be stopped and continued.
set -euo pipefail
if [[ $# -lt 2 || $1 == -h || $1 == --help ]]; then
  sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
  [[ ${1-} == -h || ${1-} == --help ]] && exit 0 || exit 2
fi
invocation="scripts/benchmark.sh $*"
data_root=$1 out=$2; shift 2
quick=0 fast=0 jobs=1
datasets=(faust_intra faust_inter shrec07)
methods=(injective-lm injective-lbfgs bijective-lm bijective-lbfgs)
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) quick=1 ;;
    --fast) fast=1 ;;
    --jobs) jobs=$2; shift ;;
    --datasets) IFS=, read -r -a datasets <<< "$2"; shift ;;
    --methods) IFS=, read -r -a methods <<< "$2"; shift ;;
    *) echo "benchmark.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
repo=$(cd "$(dirname "$0")/.." && pwd)
batch=$repo/build/bin/match-batch
[[ -x $batch ]] || { echo "benchmark.sh: $batch not built (scripts/build.sh)" >&2; exit 2; }
[[ -d $data_root ]] || { echo "benchmark.sh: data root $data_root is not a directory" >&2; exit 2; }
mkdir -p "$out"

declare -A titles=([faust_intra]="FAUST_r intra-class" [faust_inter]="FAUST_r inter-class" [shrec07]="SHREC'07")
declare -A fast_configs=([faust_intra]=fast/faust_intra.yaml [faust_inter]=fast/faust_inter.yaml [shrec07]=fast/shrec.yaml)
declare -A quick_pairs=([faust_intra]=000-001 [faust_inter]=000-010 [shrec07]=plier-201-203,glasses-42-43)
start=$(date -u +%s)
failed=()
for ds in "${datasets[@]}"; do
  manifest=$repo/configs/manifests/$ds.yaml
  [[ -f $manifest ]] || { echo "benchmark.sh: no manifest $manifest" >&2; exit 2; }
  for method in "${methods[@]}"; do
    # harmonic-<model>-<solver>: the RHM-style baseline (energy.model: harmonic), same model and solver.
    energy=elastic base=$method
    if [[ $method == harmonic-* ]]; then energy=harmonic base=${method#harmonic-}; fi
    model=${base%-*} solver=${base##*-}
    args=(--manifest "$manifest" --data-root "$data_root" --output "$out/$ds/$method" --jobs "$jobs"
          --set "model=$model" --set "solver.path=$solver" --set "energy.model=$energy")
    if (( fast )); then
      [[ -n ${fast_configs[$ds]-} ]] || { echo "benchmark.sh: no fast config for $ds" >&2; exit 2; }
      args+=(--config "$repo/configs/${fast_configs[$ds]}")
    fi
    if (( quick )); then
      args+=(--only "${quick_pairs[$ds]}" --set iterations.max=20 --set schedule.beta.iterations=15)
    fi
    echo "== $ds / $method"
    # A failed pair is reported in the tables; carry on with the rest.
    "$batch" "${args[@]}" || failed+=("$ds/$method (exit $?)")
  done
  /usr/bin/python3 "$repo/scripts/benchmark_report.py" "$out/$ds" --title "${titles[$ds]:-$ds}" \
    --methods "$(IFS=,; echo "${methods[*]}")" || failed+=("$ds report")
done

# The combined report, with what produced it.
commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git -C "$repo" status --porcelain --untracked-files=no 2>/dev/null | head -1)
cpu=$(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo 2>/dev/null || true)
{
  echo "# libmatch benchmark report"
  echo
  echo "- command: \`$invocation\` (from $repo)"
  echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'), wall time of this invocation $(( $(date -u +%s) - start )) s"
  echo "- commit: $commit${dirty:+ (with local changes)}"
  echo "- machine: $(nproc) cores${cpu:+ ($cpu)}, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo)"
  if (( fast )); then echo "- configs: configs/fast/ (β ramp over 30 outer iterations, CG-based LM steps)"
  else echo "- configs: the paper's parameters (configs/faust_intra.yaml, faust_inter.yaml, shrec.yaml)"; fi
  if (( quick )); then echo "- **quick run**: a few pairs, 20 outer iterations — a smoke test of the pipeline, not the paper's protocol"; fi
  echo
  for ds in "${datasets[@]}"; do
    if [[ -f $out/$ds/report.md ]]; then
      sed -E "s#\]\(([^)]+\.png)\)#](${ds}/\1)#g" "$out/$ds/report.md"
      echo
    fi
  done
} > "$out/report.md.tmp"
mv "$out/report.md.tmp" "$out/report.md"
echo "report: $out/report.md"
if (( ${#failed[@]} )); then
  echo "benchmark.sh: incomplete: ${failed[*]}" >&2
  exit 3
fi
