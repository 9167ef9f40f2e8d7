#include "libmatch/eval/ground_truth_files.h"

#include <filesystem>
#include <vector>

#include "libmatch/mesh/map_io.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

Eigen::VectorXi ToVector(const std::vector<int>& ids) {
  return Eigen::Map<const Eigen::VectorXi>(ids.data(), static_cast<Eigen::Index>(ids.size()));
}

void RequireSameLength(const std::string& a, size_t na, const std::string& b, size_t nb) {
  if (na != nb)
    throw InputError("ground truth: " + a + " has " + std::to_string(na) + " lines but " + b +
                     " has " + std::to_string(nb));
}

}  // namespace

std::optional<GroundTruth> LoadGroundTruth(const GroundTruthFiles& files,
                                           const TriangleMesh& source, const TriangleMesh& target) {
  if (files.type == "none") return std::nullopt;
  if (files.source.empty())
    throw InputError("ground truth of type " + files.type + ": no source file given");
  if (files.type == "v2v")
    return GroundTruthFromVertexMap(
        ReadVertexMap(files.source, source.num_vertices(), target.num_vertices()), target.F());
  if (files.type == "map") {
    const SurfaceMap map = ReadSurfaceMap(files.source, source.num_vertices(),
                                          target.num_vertices(), target.num_faces());
    GroundTruth gt;
    gt.source_vertices = Eigen::VectorXi::LinSpaced(map.size(), 0, map.size() - 1);
    gt.target_points = map.points();
    return gt;
  }
  if (files.target.empty())
    throw InputError("ground truth of type " + files.type + ": no target file given");
  if (files.type == "vts") {
    const std::vector<int> a = ReadFaustVts(files.source, source.num_vertices());
    const std::vector<int> b = ReadFaustVts(files.target, target.num_vertices());
    RequireSameLength(files.source, a.size(), files.target, b.size());
    std::string symmetric = files.target_symmetric;
    const std::string& t = files.target;
    if (symmetric.empty() && files.find_symmetric && t.size() > 4 &&
        t.compare(t.size() - 4, 4, ".vts") == 0 &&
        (t.size() < 8 || t.compare(t.size() - 8, 8, ".sym.vts") != 0)) {
      const std::string candidate = t.substr(0, t.size() - 4) + ".sym.vts";
      if (std::filesystem::exists(candidate)) symmetric = candidate;
    }
    if (symmetric.empty()) return GroundTruthFromVertexPairs(ToVector(a), ToVector(b), target.F());
    const std::vector<int> s = ReadFaustVts(symmetric, target.num_vertices());
    RequireSameLength(files.source, a.size(), symmetric, s.size());
    const Eigen::VectorXi sv = ToVector(s);
    return GroundTruthFromVertexPairs(ToVector(a), ToVector(b), target.F(), &sv);
  }
  if (files.type == "landmarks") {
    const std::vector<int> a = ReadShrecLandmarks(files.source, source.num_vertices());
    const std::vector<int> b = ReadShrecLandmarks(files.target, target.num_vertices());
    RequireSameLength(files.source, a.size(), files.target, b.size());
    if (files.skip_landmarks < 0 || files.skip_landmarks >= static_cast<int>(a.size()))
      throw InputError("ground truth: skipping " + std::to_string(files.skip_landmarks) +
                       " of the " + std::to_string(a.size()) + " landmarks in " + files.source +
                       " leaves none to evaluate");
    const std::vector<int> a_kept(a.begin() + files.skip_landmarks, a.end());
    const std::vector<int> b_kept(b.begin() + files.skip_landmarks, b.end());
    return GroundTruthFromVertexPairs(ToVector(a_kept), ToVector(b_kept), target.F());
  }
  throw InputError("unknown ground truth type '" + files.type +
                   "' (expected none, vts, landmarks, v2v or map)");
}

}  // namespace libmatch
