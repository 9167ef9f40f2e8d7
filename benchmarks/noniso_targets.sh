#!/usr/bin/env bash
# Issue 14 target tables: SHREC'07 forward pairs a -> b (a < b) of glasses, airplane, teddy, plier
# and the six TOSCA man <-> woman pairs, refined by the elastic configs/fast/nonisometric.yaml and
# the harmonic configs/fast/nonisometric_harmonic.yaml from the SAME initial maps (init-map once,
# then `initial_map.method: map_file`). Prints the per-pair rows and the class table as Markdown.
#   [JOBS=2] [ONLY=regex of pair names] [ELASTIC_SET="energy.eta=0.001 ..."] [HARMONIC_SET="..."] \
#     [ELASTIC_CONFIG=configs/nonisometric.yaml (the slow config; relative to the repository)] \
#     [CONFIGS="elastic harmonic" (empty: the initial maps only)] \
#     benchmarks/noniso_targets.sh BUILD_DIR DATA_DIR OUT_DIR INIT [shrec] [tosca] \
#       [shrec_reverse] [tosca_heldout]
# shrec_reverse, tosca_heldout: held-out pairs (the reverse SHREC'07 pairs b -> a; the twelve
# TOSCA man <-> woman pairs outside test_pairs.txt) for settings tuned on the default sets.
# INIT: hot (where init-map refuses it, hot_or_spectral, then spectral: teddy 163 is genus 1) |
# spectral (landmark guidance `select`, as the configs); OUT_DIR/<pair>/init_method says which.
# Runs whose OUT_DIR/<pair>/<config>/summary.json exists are not repeated. Each match: threads=1.
set -euo pipefail
B=$(realpath "${1:?build dir}")/bin
DATA=$(realpath "${2:?data dir}")
OUT=${3:?output dir}
INIT=${4:?hot or spectral}
shift 4
SETS=${*:-shrec tosca}
JOBS=${JOBS:-2}
CONFIGS=${CONFIGS-elastic harmonic}
ELASTIC_CONFIG=${ELASTIC_CONFIG:-configs/fast/nonisometric.yaml}
ROOT=${ROOT:-$(cd "$(dirname "$0")/.." && pwd)}
mkdir -p "$OUT"
OUT=$(realpath "$OUT")

# shellcheck source=benchmarks/noniso_pairs.sh
source "$(dirname "${BASH_SOURCE[0]}")/noniso_pairs.sh"

# One line per pair: name class source target source_vts target_vts landmark_lines gt_type skip
pairs() {
  local set cls a b src tgt svts tvts lines skip
  for set in $SETS; do
    local which=all
    [ "$set" = shrec_reverse ] && set=shrec && which=reverse
    noniso_pairs "$DATA" "$set" "glasses airplane plier teddy" "$which" |
      while read -r cls a b src tgt svts tvts lines skip; do
        if [ "$set" = shrec ]; then
          echo "$cls-$a-$b $cls $src $tgt $svts $tvts $lines landmarks $skip"
        else
          echo "${a#8_}-${b#8_} $cls $src $tgt $svts $tvts $lines vts $skip"
        fi
      done
  done | grep -E "^(${ONLY:-.})" || true
}

init_pair() {  # name class src tgt svts tvts lines gt skip
  local dir=$OUT/$1
  [ -s "$dir/P.map" ] && return 0
  mkdir -p "$dir"
  local args=(--source "$3" --target "$4" --source-vts "$5" --target-vts "$6" --landmark-lines "$7"
              --output "$dir/P.map" --reverse-output "$dir/Q.map")
  # hot: where HOT refuses or fails, hot_or_spectral, then spectral (the method used: init_method)
  local methods=("spectral --select-guidance")
  [ "$INIT" = hot ] && methods=("hot" "hot_or_spectral --select-guidance" "${methods[@]}")
  for m in "${methods[@]}"; do
    # shellcheck disable=SC2086
    if "$B/init-map" "${args[@]}" --method $m > "$dir/init.log" 2>&1; then
      echo "${m%% *}" > "$dir/init_method"
      return 0
    fi
    echo "$1: init-map --method $m failed: $(tail -n 1 "$dir/init.log")" >&2
  done
  return 1
}

match_pair() {  # config name class src tgt svts tvts lines gt skip
  [ $# -ge 10 ] || return 0  # no pair (e.g. CONFIGS=""): the rm -rf below must never see $OUT/
  local cfg=$1; shift
  local dir=$OUT/$1/$cfg
  [ -s "$dir/summary.json" ] && return 0
  local file=$ROOT/$ELASTIC_CONFIG extra=${ELASTIC_SET:-}
  [ "$cfg" = harmonic ] && file=$ROOT/configs/fast/nonisometric_harmonic.yaml && extra=${HARMONIC_SET:-}
  local sets=(source="$3" target="$4" initial_map.method=map_file initial_map.file="$OUT/$1/P.map"
              initial_map.reverse_file="$OUT/$1/Q.map" initial_map.source_landmarks="$5"
              initial_map.target_landmarks="$6" "initial_map.landmark_lines=[$7]"
              ground_truth.type="$8" ground_truth.source="$5" ground_truth.target="$6"
              ground_truth.skip_landmarks="$9" threads=1 output.panel=false)
  for kv in $extra; do sets+=("$kv"); done
  local setargs=()
  for kv in "${sets[@]}"; do setargs+=(--set "$kv"); done
  rm -rf "$dir"
  "$B/match" --config "$file" "${setargs[@]}" --output "$dir" --quiet > "$OUT/$1/$cfg.log" 2>&1 ||
    echo "$1 $cfg: match failed (exit $?), see $OUT/$1/$cfg.log" >&2
}

export -f init_pair match_pair
export B OUT INIT ROOT ELASTIC_SET HARMONIC_SET ELASTIC_CONFIG
# shellcheck disable=SC2086  # a pair line and CONFIGS are word lists
pairs | while read -r line; do init_pair $line; done
pairs | while read -r line; do for cfg in $CONFIGS; do echo "$cfg $line"; done; done | xargs -r -P "$JOBS" -L 1 bash -c 'match_pair "$@"' _
# shellcheck disable=SC2086
[ -z "$CONFIGS" ] || python3 "$ROOT/benchmarks/noniso_targets_table.py" "$OUT" $CONFIGS
