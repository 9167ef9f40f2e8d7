#include "libmatch/eval/map_diagnostics.h"

#include <cmath>
#include <string>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/util/error.h"

namespace libmatch {

MapDiagnosticsEvaluator::MapDiagnosticsEvaluator(const TriangleMesh& source,
                                                 const TriangleMesh& target, bool common_scale)
    : source_(source), target_(target), common_scale_(common_scale) {
  if (!(source.total_area() > 0.0) || !(target.total_area() > 0.0))
    throw InputError("map diagnostics: a mesh has zero area");
  // Curvature is 1/length: at unit area it scales by √A (MeanCurvatureError's convention).
  const double source_area = common_scale ? target.total_area() : source.total_area();
  source_curvature_ = MeanCurvature(source) * std::sqrt(source_area);
  target_curvature_ = MeanCurvature(target) * std::sqrt(target.total_area());
}

MapDiagnostics MapDiagnosticsEvaluator::Evaluate(const SurfaceMap& P) const {
  if (P.size() != source_.num_vertices())
    throw InputError("map diagnostics: the map has " + std::to_string(P.size()) +
                     " rows but the source has " + std::to_string(source_.num_vertices()) +
                     " vertices");
  P.Check(target_.num_faces(), 1e-6);
  MapDiagnostics d;
  const Eigen::VectorXd pulled = P.Apply(target_curvature_, target_.F()).col(0);
  const Eigen::VectorXd mass = source_.vertex_mass() / source_.total_area();
  d.curvature_error =
      std::sqrt((mass.array() * (pulled - source_curvature_).array().square()).sum());

  OrientationOptions orientation_options;
  orientation_options.common_scale = common_scale_;
  const OrientationCheck orientation = CheckOrientation(source_, target_, P, orientation_options);
  d.flipped_triangles = orientation.num_flipped;
  d.degenerate_triangles = orientation.num_degenerate;
  d.flipped_large_triangles = orientation.num_flipped_large;

  const Eigen::VectorXd area = AreaDistortion(
      source_.V(), P.Apply(target_.V(), target_.F()), source_.F(),
      common_scale_ ? target_.total_area() : source_.total_area(), target_.total_area());
  double sum = 0.0;
  int finite = 0;
  for (int f = 0; f < area.size(); ++f)
    if (std::isfinite(area(f))) sum += area(f), ++finite;
  d.area_distortion_mean = finite > 0 ? sum / finite : 0.0;
  return d;
}

MapDiagnostics ComputeMapDiagnostics(const TriangleMesh& source, const TriangleMesh& target,
                                     const SurfaceMap& P, bool common_scale) {
  return MapDiagnosticsEvaluator(source, target, common_scale).Evaluate(P);
}

}  // namespace libmatch
