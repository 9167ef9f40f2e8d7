// Cheap per-iteration measures of what the refinement does to a map (issue 14): the mean-curvature
// mismatch ‖P H̃ − H‖_X, the number of flipped mapped triangles and the mean area distortion —
// the quantities that show where a run starts to fold or to drift off the features. No ground
// truth, no geodesics: O(#F) per call once the curvatures are cached, so the matcher can log them
// every few outer iterations. The values equal those of EvaluateMap (eval/map_evaluation.h) for
// the same map and options.
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct MapDiagnostics {
  double curvature_error = 0;  // ‖P H̃ − H‖_X, both meshes at unit area (eval/curvature.h)
  int flipped_triangles = 0;   // mapped source triangles inverted against the target (distortion.h)
  int degenerate_triangles = 0;
  // The flipped ones whose mapped area is ≥ 1 % of the rest area, both at unit area (folds;
  // OrientationOptions' default). −1: unknown (a log.csv row of an earlier version, read back
  // by --resume).
  int flipped_large_triangles = 0;
  double area_distortion_mean = 0;  // mean |log a/â| over the non-degenerate triangles
};

// For repeated use on one pair: caches both meshes' mean curvatures. source, target: the meshes
// the maps run between (they must outlive the object). common_scale: partial matching, both
// meshes keep their relative size (as EvaluationOptions::partial).
class MapDiagnosticsEvaluator {
 public:
  MapDiagnosticsEvaluator(const TriangleMesh& source, const TriangleMesh& target,
                          bool common_scale = false);
  // P: #V(source) rows on target faces. Throws InputError if P does not fit the meshes.
  MapDiagnostics Evaluate(const SurfaceMap& P) const;

 private:
  const TriangleMesh& source_;
  const TriangleMesh& target_;
  bool common_scale_;
  Eigen::VectorXd source_curvature_;  // #V, at unit area
  Eigen::MatrixXd target_curvature_;  // #Ṽ×1, at unit area
};

// One-off form of MapDiagnosticsEvaluator::Evaluate.
MapDiagnostics ComputeMapDiagnostics(const TriangleMesh& source, const TriangleMesh& target,
                                     const SurfaceMap& P, bool common_scale = false);

}  // namespace libmatch
