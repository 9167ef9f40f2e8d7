# TOSCA non-isometric humans: the six man <-> woman pairs of tosca_noniso/test_pairs.txt (a man
# and a woman, independently remeshed to ~5K vertices; issue 14). Paths are relative to the data root
# given to match-batch (--data-root, e.g. ../shared/data). Parameters: configs/fast/nonisometric.yaml
# (spectral initial maps (select), 50 iterations; configs/nonisometric.yaml: HOT initial maps and
# the paper's 200-iteration schedule, 10x the time) from 7 landmarks = lines 0, 128, ..., 768 of the
# dense correspondence files, and the error measured on all 900 lines of those files (protocol in
# tosca_noniso/README).
#   build/bin/match-batch --manifest configs/manifests/tosca_noniso.yaml --data-root ../shared/data
#   build/bin/match-batch --manifest configs/manifests/tosca_noniso.yaml --data-root ../shared/data \
#       --config configs/nonisometric.yaml
description: TOSCA man <-> woman (6 pairs)
config: ../fast/nonisometric.yaml
set:
  initial_map.landmark_lines: [0, 128, 256, 384, 512, 640, 768]
  ground_truth.type: vts
  ground_truth.skip_landmarks: 0
pairs:
  - name: man_01-woman_01
    group: tosca
    source: tosca_noniso/off/8_man_01.off
    target: tosca_noniso/off/8_woman_01.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_man_01.vts, target_landmarks: tosca_noniso/corres/8_woman_01.vts}
    ground_truth: {source: tosca_noniso/corres/8_man_01.vts, target: tosca_noniso/corres/8_woman_01.vts}
  - name: man_02-woman_02
    group: tosca
    source: tosca_noniso/off/8_man_02.off
    target: tosca_noniso/off/8_woman_02.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_man_02.vts, target_landmarks: tosca_noniso/corres/8_woman_02.vts}
    ground_truth: {source: tosca_noniso/corres/8_man_02.vts, target: tosca_noniso/corres/8_woman_02.vts}
  - name: man_03-woman_03
    group: tosca
    source: tosca_noniso/off/8_man_03.off
    target: tosca_noniso/off/8_woman_03.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_man_03.vts, target_landmarks: tosca_noniso/corres/8_woman_03.vts}
    ground_truth: {source: tosca_noniso/corres/8_man_03.vts, target: tosca_noniso/corres/8_woman_03.vts}
  - name: woman_01-man_02
    group: tosca
    source: tosca_noniso/off/8_woman_01.off
    target: tosca_noniso/off/8_man_02.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_woman_01.vts, target_landmarks: tosca_noniso/corres/8_man_02.vts}
    ground_truth: {source: tosca_noniso/corres/8_woman_01.vts, target: tosca_noniso/corres/8_man_02.vts}
  - name: woman_02-man_03
    group: tosca
    source: tosca_noniso/off/8_woman_02.off
    target: tosca_noniso/off/8_man_03.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_woman_02.vts, target_landmarks: tosca_noniso/corres/8_man_03.vts}
    ground_truth: {source: tosca_noniso/corres/8_woman_02.vts, target: tosca_noniso/corres/8_man_03.vts}
  - name: woman_03-man_01
    group: tosca
    source: tosca_noniso/off/8_woman_03.off
    target: tosca_noniso/off/8_man_01.off
    initial_map: {source_landmarks: tosca_noniso/corres/8_woman_03.vts, target_landmarks: tosca_noniso/corres/8_man_01.vts}
    ground_truth: {source: tosca_noniso/corres/8_woman_03.vts, target: tosca_noniso/corres/8_man_01.vts}
