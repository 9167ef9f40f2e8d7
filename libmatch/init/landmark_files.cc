#include "libmatch/init/landmark_files.h"

#include "libmatch/mesh/map_io.h"
#include "libmatch/util/error.h"

namespace libmatch {

LandmarkPairs ReadLandmarkFiles(const LandmarkFiles& files, int source_vertices,
                                int target_vertices) {
  LandmarkPairs lm;
  if (!files.pairs.empty()) {
    if (!files.source_vts.empty() || !files.target_vts.empty())
      throw InputError("landmarks: give either a pairs file or two .vts files, not both");
    if (!files.lines.empty())
      throw InputError("landmark lines select lines of .vts files, not of a pairs file");
    lm.pairs = ReadLandmarkPairs(files.pairs, source_vertices, target_vertices);
  } else if (!files.source_vts.empty() || !files.target_vts.empty()) {
    if (files.source_vts.empty() || files.target_vts.empty())
      throw InputError("landmarks: the source and target .vts files go together");
    const std::vector<int> a = ReadVts(files.source_vts, source_vertices);
    const std::vector<int> b = ReadVts(files.target_vts, target_vertices);
    if (a.size() != b.size())
      throw InputError(files.source_vts + " and " + files.target_vts + " have " +
                       std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                       " landmarks; line k must correspond to line k");
    std::vector<int> lines = files.lines;
    if (lines.empty())
      for (size_t k = 0; k < a.size(); ++k) lines.push_back(static_cast<int>(k));
    for (const int k : lines) {
      if (k < 0 || k >= static_cast<int>(a.size()))
        throw InputError("landmark line " + std::to_string(k) + " is outside [0, " +
                         std::to_string(a.size()) + ") (0-based: the first landmark of " +
                         files.source_vts + " is line 0)");
      lm.pairs.emplace_back(a[k], b[k]);
    }
  } else if (!files.lines.empty()) {
    throw InputError("landmark lines need the source and target .vts files");
  }
  CheckLandmarks(lm, source_vertices, target_vertices);
  return lm;
}

}  // namespace libmatch
