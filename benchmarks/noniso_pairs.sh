# shellcheck shell=bash
# The SHREC'07 and TOSCA non-isometric pairs of the benchmark scripts (noniso_targets.sh,
# hot_init_report.sh), which source this file. Data layout: /work/shared/data/README.md.

# The SHREC'07 classes with landmarks, and of each its three models and landmark count.
SHREC07_CLASSES="glasses airplane teddy plier"
shrec07_class() {  # CLASS -> "m1 m2 m3 landmarks"
  case $1 in
  glasses) echo "41 42 43 5" ;;
  airplane) echo "61 62 63 5" ;;
  teddy) echo "161 162 163 9" ;;
  plier) echo "201 202 203 4" ;;
  *) echo "unknown SHREC'07 class $1" >&2; return 2 ;;
  esac
}

# noniso_pairs DATA_DIR SET [CLASSES] [all|first|reverse]: one line per pair,
#   class source_id target_id source.off target.off source.vts target.vts landmark_lines skip
# shrec: the forward pairs a -> b (a < b) of each class in CLASSES (default SHREC07_CLASSES), all
#   three, only the first (m1 -> m2) or the three reverse pairs b -> a; the landmarks are the
#   ground truth, skip = their count.
# tosca: the man <-> woman pairs of tosca_noniso/test_pairs.txt (class "tosca", skip 0).
# tosca_heldout: the other twelve ordered man <-> woman pairs (every man_i -> woman_j and
#   woman_j -> man_i not in test_pairs.txt), a held-out set for settings tuned on the six.
noniso_pairs() {
  local data=$1 set=$2 classes=${3:-$SHREC07_CLASSES} which=${4:-all}
  local d cls models m1 m2 m3 n lines p q a b pair
  case $set in
  shrec)
    d=$data/shrec07
    for cls in $classes; do
      models=$(shrec07_class "$cls") || return 2
      read -r m1 m2 m3 n <<< "$models"
      lines=$(seq -s, 0 $(( n - 1 )))
      for p in "$m1 $m2" "$m1 $m3" "$m2 $m3"; do
        read -r a b <<< "$p"
        [ "$which" = reverse ] && read -r b a <<< "$p"
        echo "$cls $a $b $d/meshes/$a.off $d/meshes/$b.off $d/landmarks/$a.vts $d/landmarks/$b.vts $lines $n"
        [ "$which" = first ] && break
      done
    done ;;
  tosca)
    d=$data/tosca_noniso
    while read -r a b; do
      [ -z "$a" ] && continue
      echo "tosca $a $b $d/off/$a.off $d/off/$b.off $d/corres/$a.vts $d/corres/$b.vts 0,128,256,384,512,640,768 0"
    done < "$d/test_pairs.txt" ;;
  tosca_heldout)
    d=$data/tosca_noniso
    for p in 1 2 3; do
      for q in 1 2 3; do
        for pair in "8_man_0$p 8_woman_0$q" "8_woman_0$q 8_man_0$p"; do
          read -r a b <<< "$pair"
          grep -qx "$a $b" "$d/test_pairs.txt" && continue
          echo "tosca $a $b $d/off/$a.off $d/off/$b.off $d/corres/$a.vts $d/corres/$b.vts 0,128,256,384,512,640,768 0"
        done
      done
    done ;;
  *) echo "unknown pair set $set (shrec, tosca or tosca_heldout)" >&2; return 2 ;;
  esac
}
