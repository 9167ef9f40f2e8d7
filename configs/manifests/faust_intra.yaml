# FAUST_r intra-class pairs (same subject, different pose; paper §6.1), the ten of
# faust_r/test_pairs.txt in the shared subset. Paths are relative to the data root given to
# match-batch (--data-root, e.g. ../shared/data); the data is never part of this repository.
# Parameters: configs/faust_intra.yaml (injective, alpha 20, eta 0.01, beta 1e3 -> 2e5), spectral
# initial map from 7 landmarks = lines 0, 800, ..., 4800 of the dense correspondence files (the
# config's initial_map.landmark_lines); dense ground truth from the same files.
#   build/bin/match-batch --manifest configs/manifests/faust_intra.yaml --data-root ../shared/data
description: FAUST_r intra-class (10 pairs)
config: ../faust_intra.yaml
pairs:
  - name: 000-001
    group: intra
    source: faust_r/off/tr_reg_000.off
    target: faust_r/off/tr_reg_001.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_000.vts, target_landmarks: faust_r/corres/tr_reg_001.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_000.vts
      target: faust_r/corres/tr_reg_001.vts
      target_symmetric: faust_r/corres/tr_reg_001.sym.vts
  - name: 000-004
    group: intra
    source: faust_r/off/tr_reg_000.off
    target: faust_r/off/tr_reg_004.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_000.vts, target_landmarks: faust_r/corres/tr_reg_004.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_000.vts
      target: faust_r/corres/tr_reg_004.vts
      target_symmetric: faust_r/corres/tr_reg_004.sym.vts
  - name: 000-006
    group: intra
    source: faust_r/off/tr_reg_000.off
    target: faust_r/off/tr_reg_006.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_000.vts, target_landmarks: faust_r/corres/tr_reg_006.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_000.vts
      target: faust_r/corres/tr_reg_006.vts
      target_symmetric: faust_r/corres/tr_reg_006.sym.vts
  - name: 002-003
    group: intra
    source: faust_r/off/tr_reg_002.off
    target: faust_r/off/tr_reg_003.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_002.vts, target_landmarks: faust_r/corres/tr_reg_003.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_002.vts
      target: faust_r/corres/tr_reg_003.vts
      target_symmetric: faust_r/corres/tr_reg_003.sym.vts
  - name: 002-007
    group: intra
    source: faust_r/off/tr_reg_002.off
    target: faust_r/off/tr_reg_007.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_002.vts, target_landmarks: faust_r/corres/tr_reg_007.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_002.vts
      target: faust_r/corres/tr_reg_007.vts
      target_symmetric: faust_r/corres/tr_reg_007.sym.vts
  - name: 004-009
    group: intra
    source: faust_r/off/tr_reg_004.off
    target: faust_r/off/tr_reg_009.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_004.vts, target_landmarks: faust_r/corres/tr_reg_009.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_004.vts
      target: faust_r/corres/tr_reg_009.vts
      target_symmetric: faust_r/corres/tr_reg_009.sym.vts
  - name: 005-006
    group: intra
    source: faust_r/off/tr_reg_005.off
    target: faust_r/off/tr_reg_006.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_005.vts, target_landmarks: faust_r/corres/tr_reg_006.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_005.vts
      target: faust_r/corres/tr_reg_006.vts
      target_symmetric: faust_r/corres/tr_reg_006.sym.vts
  - name: 007-008
    group: intra
    source: faust_r/off/tr_reg_007.off
    target: faust_r/off/tr_reg_008.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_007.vts, target_landmarks: faust_r/corres/tr_reg_008.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_007.vts
      target: faust_r/corres/tr_reg_008.vts
      target_symmetric: faust_r/corres/tr_reg_008.sym.vts
  - name: 001-004
    group: intra
    source: faust_r/off/tr_reg_001.off
    target: faust_r/off/tr_reg_004.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_001.vts, target_landmarks: faust_r/corres/tr_reg_004.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_001.vts
      target: faust_r/corres/tr_reg_004.vts
      target_symmetric: faust_r/corres/tr_reg_004.sym.vts
  - name: 001-009
    group: intra
    source: faust_r/off/tr_reg_001.off
    target: faust_r/off/tr_reg_009.off
    initial_map: {source_landmarks: faust_r/corres/tr_reg_001.vts, target_landmarks: faust_r/corres/tr_reg_009.vts}
    ground_truth:
      source: faust_r/corres/tr_reg_001.vts
      target: faust_r/corres/tr_reg_009.vts
      target_symmetric: faust_r/corres/tr_reg_009.sym.vts
