// Landmark correspondences named by files — the one reader behind `match` (initial_map.landmarks,
// .source_landmarks, .target_landmarks, .landmark_lines) and `init-map` (--landmarks,
// --source-vts, --target-vts, --landmark-lines).
#pragma once

#include <string>
#include <vector>

#include "libmatch/init/landmarks.h"

namespace libmatch {

struct LandmarkFiles {
  std::string pairs;  // "source_vertex target_vertex" per line (0-based ids)
  std::string source_vts,
      target_vts;  // two .vts files (SHREC'07 or FAUST_r) whose line k correspond
  // 0-based indices of the .vts data lines to use (comments and blank lines not counted); empty:
  // all.
  std::vector<int> lines;
  bool empty() const { return pairs.empty() && source_vts.empty() && target_vts.empty(); }
};

// The pairs the files name (empty when none is named). Throws InputError naming the file or the
// offending line index: a .vts file without its partner, files of different lengths, a line index
// outside [0, #lines), `lines` without .vts files, ids out of range, a vertex used twice.
LandmarkPairs ReadLandmarkFiles(const LandmarkFiles& files, int source_vertices,
                                int target_vertices);

}  // namespace libmatch
