# FAUST_r inter-class pairs (different subjects; paper §6.1): 000-010, 010-020, ..., 080-090.
# Paths are relative to the data root given to match-batch (--data-root, e.g. ../shared/data).
# Parameters: configs/faust_inter.yaml (bijective, alpha 20, eta 0.001, gamma 2e4, beta 1e3 -> 2e5),
# spectral initial map from 7 landmarks = lines 0, 800, ..., 4800 of the dense correspondence
# files (the config's initial_map.landmark_lines); dense ground truth from the same files.
#   build/bin/match-batch --manifest configs/manifests/faust_inter.yaml --data-root ../shared/data
description: FAUST_r inter-class (9 pairs)
config: ../faust_inter.yaml
pairs:
  - name: 000-010
    group: inter
    source: faust_r/off/tr_reg_000.off
    target: faust_r/off/tr_reg_010.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_000.vts, target_landmarks: faust_r/corres/tr_reg_010.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_000.vts
      target: faust_r/corres/tr_reg_010.vts
      target_symmetric: faust_r/corres/tr_reg_010.sym.vts
  - name: 010-020
    group: inter
    source: faust_r/off/tr_reg_010.off
    target: faust_r/off/tr_reg_020.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_010.vts, target_landmarks: faust_r/corres/tr_reg_020.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_010.vts
      target: faust_r/corres/tr_reg_020.vts
      target_symmetric: faust_r/corres/tr_reg_020.sym.vts
  - name: 020-030
    group: inter
    source: faust_r/off/tr_reg_020.off
    target: faust_r/off/tr_reg_030.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_020.vts, target_landmarks: faust_r/corres/tr_reg_030.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_020.vts
      target: faust_r/corres/tr_reg_030.vts
      target_symmetric: faust_r/corres/tr_reg_030.sym.vts
  - name: 030-040
    group: inter
    source: faust_r/off/tr_reg_030.off
    target: faust_r/off/tr_reg_040.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_030.vts, target_landmarks: faust_r/corres/tr_reg_040.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_030.vts
      target: faust_r/corres/tr_reg_040.vts
      target_symmetric: faust_r/corres/tr_reg_040.sym.vts
  - name: 040-050
    group: inter
    source: faust_r/off/tr_reg_040.off
    target: faust_r/off/tr_reg_050.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_040.vts, target_landmarks: faust_r/corres/tr_reg_050.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_040.vts
      target: faust_r/corres/tr_reg_050.vts
      target_symmetric: faust_r/corres/tr_reg_050.sym.vts
  - name: 050-060
    group: inter
    source: faust_r/off/tr_reg_050.off
    target: faust_r/off/tr_reg_060.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_050.vts, target_landmarks: faust_r/corres/tr_reg_060.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_050.vts
      target: faust_r/corres/tr_reg_060.vts
      target_symmetric: faust_r/corres/tr_reg_060.sym.vts
  - name: 060-070
    group: inter
    source: faust_r/off/tr_reg_060.off
    target: faust_r/off/tr_reg_070.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_060.vts, target_landmarks: faust_r/corres/tr_reg_070.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_060.vts
      target: faust_r/corres/tr_reg_070.vts
      target_symmetric: faust_r/corres/tr_reg_070.sym.vts
  - name: 070-080
    group: inter
    source: faust_r/off/tr_reg_070.off
    target: faust_r/off/tr_reg_080.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_070.vts, target_landmarks: faust_r/corres/tr_reg_080.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_070.vts
      target: faust_r/corres/tr_reg_080.vts
      target_symmetric: faust_r/corres/tr_reg_080.sym.vts
  - name: 080-090
    group: inter
    source: faust_r/off/tr_reg_080.off
    target: faust_r/off/tr_reg_090.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_080.vts, target_landmarks: faust_r/corres/tr_reg_090.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_080.vts
      target: faust_r/corres/tr_reg_090.vts
      target_symmetric: faust_r/corres/tr_reg_090.sym.vts
