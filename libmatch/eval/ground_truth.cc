#include "libmatch/eval/ground_truth.h"

#include <cmath>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

void GroundTruth::Check(int num_source_vertices, int num_target_faces) const {
  if (static_cast<int>(target_points.size()) != size())
    throw InputError("ground truth: " + std::to_string(size()) + " source vertices but " +
                     std::to_string(target_points.size()) + " target points");
  if (has_symmetric() && static_cast<int>(symmetric_target_points.size()) != size())
    throw InputError("ground truth: " + std::to_string(size()) + " pairs but " +
                     std::to_string(symmetric_target_points.size()) + " symmetric target points");
  for (int k = 0; k < size(); ++k)
    if (source_vertices(k) < 0 || source_vertices(k) >= num_source_vertices)
      throw InputError("ground truth pair " + std::to_string(k) + ": source vertex " +
                       std::to_string(source_vertices(k)) + " is outside [0, " +
                       std::to_string(num_source_vertices) + ")");
  SurfaceMap(target_points).Check(num_target_faces, 1e-6);
  if (has_symmetric()) SurfaceMap(symmetric_target_points).Check(num_target_faces, 1e-6);
}

GroundTruth GroundTruthFromVertexPairs(const Eigen::VectorXi& source_vertices,
                                       const Eigen::VectorXi& target_vertices,
                                       const Faces& target_faces,
                                       const Eigen::VectorXi* symmetric_target_vertices) {
  if (source_vertices.size() != target_vertices.size())
    throw InputError("ground truth: " + std::to_string(source_vertices.size()) +
                     " source ids but " + std::to_string(target_vertices.size()) + " target ids");
  if (symmetric_target_vertices && symmetric_target_vertices->size() != source_vertices.size())
    throw InputError("ground truth: " + std::to_string(source_vertices.size()) +
                     " source ids but " + std::to_string(symmetric_target_vertices->size()) +
                     " symmetric target ids");
  GroundTruth gt;
  gt.source_vertices = source_vertices;
  gt.target_points = SurfaceMap::FromVertexMap(target_vertices, target_faces).points();
  if (symmetric_target_vertices)
    gt.symmetric_target_points =
        SurfaceMap::FromVertexMap(*symmetric_target_vertices, target_faces).points();
  return gt;
}

GroundTruth GroundTruthFromVertexMap(const Eigen::VectorXi& v2v, const Faces& target_faces) {
  return GroundTruthFromVertexPairs(Eigen::VectorXi::LinSpaced(v2v.size(), 0, v2v.size() - 1), v2v,
                                    target_faces);
}

int VertexOfSurfacePoint(const SurfacePoint& p, const Faces& F, double tolerance) {
  for (int k = 0; k < 3; ++k)
    if (p.bary(k) >= 1.0 - tolerance) return F(p.face, k);
  return -1;
}

}  // namespace libmatch
