#!/usr/bin/env bash
# Initial maps from HOT against the other initializers (nearest, orbifold, spectral) on FAUST_r,
# TOSCA man<->woman and SHREC'07, through the programs (init-map + evaluate). One Markdown row per
# pair and method: mean / median geodesic error of P, mean against the mirrored ground truth,
# flipped mapped triangles, mean over the 10 % worst measured vertices, worst of 20 source regions
# (evaluate's region_error: mean error of the worst farthest-point region, and that / the median),
# init-map wall time (both directions, file reading included).
#   [METHODS="hot ..."] [FAUST_PAIRS="000-010 ..."] [SHREC_CLASSES="glasses ..."] \
#     benchmarks/hot_init_report.sh [BUILD_DIR] [DATA_DIR] [faust|tosca|shrec ...]
set -euo pipefail
B=${1:-build}/bin
DATA=${2:-../shared/data}
shift $(( $# > 2 ? 2 : $# )) || true
SETS=${*:-faust tosca shrec}
# shellcheck source=benchmarks/noniso_pairs.sh
source "$(dirname "${BASH_SOURCE[0]}")/noniso_pairs.sh"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

row() {  # name method src tgt init-args eval-args
  local name=$1 method=$2 src=$3 tgt=$4 init_args=$5 eval_args=$6
  local t0 t1 margs=$method
  [ "$method" = nearest ] && margs="nearest --alignment landmarks+icp"
  [ "$method" = spectral-select ] && margs="spectral --select-guidance"
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # margs, init_args and eval_args are word lists
  if ! "$B/init-map" --source "$src" --target "$tgt" --method $margs $init_args \
        --output "$OUT/P.map" --reverse-output "$OUT/Q.map" > "$OUT/init.log" 2>&1; then
    echo "| $name | $method | refused: $(tail -c 120 "$OUT/init.log" | tr '\n|' '  ') | | | | | | |"
    return
  fi
  t1=$(date +%s.%N)
  rm -rf "$OUT/ev"
  # shellcheck disable=SC2086
  "$B/evaluate" --source "$src" --target "$tgt" --map "$OUT/P.map" $eval_args --geodesic heat --threads 2 \
    --output "$OUT/ev" > /dev/null
  python3 - "$OUT/ev" "$name" "$method" "$(echo "$t1 - $t0" | bc)" <<'PY'
import json, sys
d, name, method, secs = sys.argv[1:]
s = json.load(open(d + "/summary.json"))
g, r = s["geodesic_error"], s["region_error"]
mirr = g.get("mean_symmetric")
print("| %s | %s | %.4f | %.4f | %s | %d | %.4f | %.4f (%.1f×) | %.1f |" % (
    name, method, g["mean"], g["median"], "%.4f" % mirr if mirr else "–", s["flipped_triangles"],
    r["worst_decile_mean"], r["worst_mean"], r["worst_ratio"], float(secs)))
PY
}

echo "| pair | method | mean | median | mirrored | flips | worst 10 % | worst region (/ median) | time [s] |"
echo "|---|---|---|---|---|---|---|---|---|"
for set in $SETS; do
  case $set in
  faust)
    D=$DATA/faust_r
    for p in ${FAUST_PAIRS:-000-010 000-001 000-004 010-020 001-011}; do
      a=tr_reg_${p%-*}; b=tr_reg_${p#*-}
      for m in ${METHODS:-nearest orbifold spectral hot}; do
        row "FAUST $p" "$m" "$D/off/$a.off" "$D/off/$b.off" \
          "--source-vts $D/corres/$a.vts --target-vts $D/corres/$b.vts --landmark-lines 0,800,1600,2400,3200,4000,4800" \
          "--gt-vts $D/corres/$a.vts $D/corres/$b.vts"
      done
    done ;;
  tosca)
    noniso_pairs "$DATA" tosca | while read -r _ a b src tgt svts tvts lines _; do
      for m in ${METHODS:-nearest orbifold spectral hot}; do
        row "TOSCA $a→$b" "$m" "$src" "$tgt" \
          "--source-vts $svts --target-vts $tvts --landmark-lines $lines" "--gt-vts $svts $tvts"
      done
    done ;;
  shrec)
    noniso_pairs "$DATA" shrec "${SHREC_CLASSES:-$SHREC07_CLASSES}" first |
      while read -r cls a b src tgt svts tvts lines skip; do
        for m in ${METHODS:-nearest orbifold spectral-select hot}; do
          row "SHREC $cls $a→$b" "$m" "$src" "$tgt" \
            "--source-vts $svts --target-vts $tvts --landmark-lines $lines" \
            "--gt-landmarks $svts $tvts --skip-landmarks $skip"
        done
      done ;;
  esac
done
