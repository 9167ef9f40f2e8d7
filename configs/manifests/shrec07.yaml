# SHREC'07 watertight classes of the paper's Table 1, every ordered pair within a class (6 per
# class, 24 pairs). Paths are relative to the data root given to match-batch (--data-root, e.g.
# ../shared/data). Parameters: configs/shrec.yaml (bijective, alpha 20, eta 0.1, gamma 2e4, beta
# 1e3 -> 2e5 over 200 iterations), spectral initial map.
# BIM landmarks, split per class as in the paper's protocol: the first N lines (landmark_lines
# 0..N-1) feed the initializer, the remaining ones (ground_truth.skip_landmarks N) measure the
# geodesic error. The first N always include a left and a right feature, so that the initializer
# cannot settle on the mirrored map:
#   glasses  (10): lines 0-4 initialise (left leg end, left lens corner, left lens centre, bridge,
#                  right lens centre, outer side), lines 5-9 measure the error
#   airplane (11): lines 0-4 initialise (nose, left and right wing tips, centre, tailplane centre),
#                  lines 5-10 measure the error
#   teddy    (24): lines 0-8 initialise (four ear junctions, both head-body junctions, left arm
#                  junction and tip, right arm junction; as fast/nonisometric.yaml), 9-23 the error
#   plier     (7): lines 0-3 initialise (left end, right end, valley, left tip; as configs/shrec.yaml),
#                  lines 4-6 measure the error
#   build/bin/match-batch --manifest configs/manifests/shrec07.yaml --data-root ../shared/data
description: SHREC'07 glasses, airplane, teddy, plier (24 ordered pairs)
config: ../shrec.yaml
pairs:
  - name: glasses-41-42
    group: glasses
    source: shrec07/meshes/41.off
    target: shrec07/meshes/42.off
    initial_map: {source_landmarks: shrec07/landmarks/41.vts, target_landmarks: shrec07/landmarks/42.vts}
    ground_truth: {source: shrec07/landmarks/41.vts, target: shrec07/landmarks/42.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: glasses-41-43
    group: glasses
    source: shrec07/meshes/41.off
    target: shrec07/meshes/43.off
    initial_map: {source_landmarks: shrec07/landmarks/41.vts, target_landmarks: shrec07/landmarks/43.vts}
    ground_truth: {source: shrec07/landmarks/41.vts, target: shrec07/landmarks/43.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: glasses-42-41
    group: glasses
    source: shrec07/meshes/42.off
    target: shrec07/meshes/41.off
    initial_map: {source_landmarks: shrec07/landmarks/42.vts, target_landmarks: shrec07/landmarks/41.vts}
    ground_truth: {source: shrec07/landmarks/42.vts, target: shrec07/landmarks/41.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: glasses-42-43
    group: glasses
    source: shrec07/meshes/42.off
    target: shrec07/meshes/43.off
    initial_map: {source_landmarks: shrec07/landmarks/42.vts, target_landmarks: shrec07/landmarks/43.vts}
    ground_truth: {source: shrec07/landmarks/42.vts, target: shrec07/landmarks/43.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: glasses-43-41
    group: glasses
    source: shrec07/meshes/43.off
    target: shrec07/meshes/41.off
    initial_map: {source_landmarks: shrec07/landmarks/43.vts, target_landmarks: shrec07/landmarks/41.vts}
    ground_truth: {source: shrec07/landmarks/43.vts, target: shrec07/landmarks/41.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: glasses-43-42
    group: glasses
    source: shrec07/meshes/43.off
    target: shrec07/meshes/42.off
    initial_map: {source_landmarks: shrec07/landmarks/43.vts, target_landmarks: shrec07/landmarks/42.vts}
    ground_truth: {source: shrec07/landmarks/43.vts, target: shrec07/landmarks/42.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-61-62
    group: airplane
    source: shrec07/meshes/61.off
    target: shrec07/meshes/62.off
    initial_map: {source_landmarks: shrec07/landmarks/61.vts, target_landmarks: shrec07/landmarks/62.vts}
    ground_truth: {source: shrec07/landmarks/61.vts, target: shrec07/landmarks/62.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-61-63
    group: airplane
    source: shrec07/meshes/61.off
    target: shrec07/meshes/63.off
    initial_map: {source_landmarks: shrec07/landmarks/61.vts, target_landmarks: shrec07/landmarks/63.vts}
    ground_truth: {source: shrec07/landmarks/61.vts, target: shrec07/landmarks/63.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-62-61
    group: airplane
    source: shrec07/meshes/62.off
    target: shrec07/meshes/61.off
    initial_map: {source_landmarks: shrec07/landmarks/62.vts, target_landmarks: shrec07/landmarks/61.vts}
    ground_truth: {source: shrec07/landmarks/62.vts, target: shrec07/landmarks/61.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-62-63
    group: airplane
    source: shrec07/meshes/62.off
    target: shrec07/meshes/63.off
    initial_map: {source_landmarks: shrec07/landmarks/62.vts, target_landmarks: shrec07/landmarks/63.vts}
    ground_truth: {source: shrec07/landmarks/62.vts, target: shrec07/landmarks/63.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-63-61
    group: airplane
    source: shrec07/meshes/63.off
    target: shrec07/meshes/61.off
    initial_map: {source_landmarks: shrec07/landmarks/63.vts, target_landmarks: shrec07/landmarks/61.vts}
    ground_truth: {source: shrec07/landmarks/63.vts, target: shrec07/landmarks/61.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: airplane-63-62
    group: airplane
    source: shrec07/meshes/63.off
    target: shrec07/meshes/62.off
    initial_map: {source_landmarks: shrec07/landmarks/63.vts, target_landmarks: shrec07/landmarks/62.vts}
    ground_truth: {source: shrec07/landmarks/63.vts, target: shrec07/landmarks/62.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4], ground_truth.skip_landmarks: 5}
  - name: teddy-161-162
    group: teddy
    source: shrec07/meshes/161.off
    target: shrec07/meshes/162.off
    initial_map: {source_landmarks: shrec07/landmarks/161.vts, target_landmarks: shrec07/landmarks/162.vts}
    ground_truth: {source: shrec07/landmarks/161.vts, target: shrec07/landmarks/162.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: teddy-161-163
    group: teddy
    source: shrec07/meshes/161.off
    target: shrec07/meshes/163.off
    initial_map: {source_landmarks: shrec07/landmarks/161.vts, target_landmarks: shrec07/landmarks/163.vts}
    ground_truth: {source: shrec07/landmarks/161.vts, target: shrec07/landmarks/163.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: teddy-162-161
    group: teddy
    source: shrec07/meshes/162.off
    target: shrec07/meshes/161.off
    initial_map: {source_landmarks: shrec07/landmarks/162.vts, target_landmarks: shrec07/landmarks/161.vts}
    ground_truth: {source: shrec07/landmarks/162.vts, target: shrec07/landmarks/161.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: teddy-162-163
    group: teddy
    source: shrec07/meshes/162.off
    target: shrec07/meshes/163.off
    initial_map: {source_landmarks: shrec07/landmarks/162.vts, target_landmarks: shrec07/landmarks/163.vts}
    ground_truth: {source: shrec07/landmarks/162.vts, target: shrec07/landmarks/163.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: teddy-163-161
    group: teddy
    source: shrec07/meshes/163.off
    target: shrec07/meshes/161.off
    initial_map: {source_landmarks: shrec07/landmarks/163.vts, target_landmarks: shrec07/landmarks/161.vts}
    ground_truth: {source: shrec07/landmarks/163.vts, target: shrec07/landmarks/161.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: teddy-163-162
    group: teddy
    source: shrec07/meshes/163.off
    target: shrec07/meshes/162.off
    initial_map: {source_landmarks: shrec07/landmarks/163.vts, target_landmarks: shrec07/landmarks/162.vts}
    ground_truth: {source: shrec07/landmarks/163.vts, target: shrec07/landmarks/162.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8], ground_truth.skip_landmarks: 9}
  - name: plier-201-202
    group: plier
    source: shrec07/meshes/201.off
    target: shrec07/meshes/202.off
    initial_map: {source_landmarks: shrec07/landmarks/201.vts, target_landmarks: shrec07/landmarks/202.vts}
    ground_truth: {source: shrec07/landmarks/201.vts, target: shrec07/landmarks/202.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
  - name: plier-201-203
    group: plier
    source: shrec07/meshes/201.off
    target: shrec07/meshes/203.off
    initial_map: {source_landmarks: shrec07/landmarks/201.vts, target_landmarks: shrec07/landmarks/203.vts}
    ground_truth: {source: shrec07/landmarks/201.vts, target: shrec07/landmarks/203.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
  - name: plier-202-201
    group: plier
    source: shrec07/meshes/202.off
    target: shrec07/meshes/201.off
    initial_map: {source_landmarks: shrec07/landmarks/202.vts, target_landmarks: shrec07/landmarks/201.vts}
    ground_truth: {source: shrec07/landmarks/202.vts, target: shrec07/landmarks/201.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
  - name: plier-202-203
    group: plier
    source: shrec07/meshes/202.off
    target: shrec07/meshes/203.off
    initial_map: {source_landmarks: shrec07/landmarks/202.vts, target_landmarks: shrec07/landmarks/203.vts}
    ground_truth: {source: shrec07/landmarks/202.vts, target: shrec07/landmarks/203.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
  - name: plier-203-201
    group: plier
    source: shrec07/meshes/203.off
    target: shrec07/meshes/201.off
    initial_map: {source_landmarks: shrec07/landmarks/203.vts, target_landmarks: shrec07/landmarks/201.vts}
    ground_truth: {source: shrec07/landmarks/203.vts, target: shrec07/landmarks/201.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
  - name: plier-203-202
    group: plier
    source: shrec07/meshes/203.off
    target: shrec07/meshes/202.off
    initial_map: {source_landmarks: shrec07/landmarks/203.vts, target_landmarks: shrec07/landmarks/202.vts}
    ground_truth: {source: shrec07/landmarks/203.vts, target: shrec07/landmarks/202.vts}
    set: {initial_map.landmark_lines: [0, 1, 2, 3], ground_truth.skip_landmarks: 4}
