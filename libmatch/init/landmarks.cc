#include "libmatch/init/landmarks.h"

#include <set>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

LandmarkPairs LandmarkPairs::Reversed() const {
  LandmarkPairs out;
  out.pairs.reserve(pairs.size());
  for (const auto& [s, t] : pairs) out.pairs.emplace_back(t, s);
  return out;
}

void CheckLandmarks(const LandmarkPairs& landmarks, int num_source_vertices,
                    int num_target_vertices) {
  std::set<int> seen_source, seen_target;
  for (int k = 0; k < landmarks.size(); ++k) {
    const auto [s, t] = landmarks.pairs[k];
    const std::string where = "landmark pair " + std::to_string(k) + " (" + std::to_string(s) +
                              ", " + std::to_string(t) + "): ";
    if (s < 0 || s >= num_source_vertices)
      throw InputError(where + "source vertex outside [0, " + std::to_string(num_source_vertices) +
                       ")");
    if (t < 0 || t >= num_target_vertices)
      throw InputError(where + "target vertex outside [0, " + std::to_string(num_target_vertices) +
                       ")");
    if (!seen_source.insert(s).second)
      throw InputError(where + "source vertex is already used by another pair");
    if (!seen_target.insert(t).second)
      throw InputError(where + "target vertex is already used by another pair");
  }
}

}  // namespace libmatch
