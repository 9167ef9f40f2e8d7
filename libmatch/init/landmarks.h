// Landmark correspondences between a source and a target mesh: the sparse user input from which
// the initial maps are built (paper §5.2 uses them for its HOT initialisation).
#pragma once

#include <utility>
#include <vector>

namespace libmatch {

struct LandmarkPairs {
  std::vector<std::pair<int, int>> pairs;  // (source vertex, target vertex), 0-based

  int size() const { return static_cast<int>(pairs.size()); }
  bool empty() const { return pairs.empty(); }
  // The same correspondences seen from the target: (target vertex, source vertex).
  LandmarkPairs Reversed() const;
};

// Throws InputError naming the offending pair unless every source id is in [0,
// num_source_vertices), every target id in [0, num_target_vertices), and no source or target vertex
// is used twice.
void CheckLandmarks(const LandmarkPairs& landmarks, int num_source_vertices,
                    int num_target_vertices);

}  // namespace libmatch
