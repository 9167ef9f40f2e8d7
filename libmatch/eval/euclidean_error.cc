#include "libmatch/eval/euclidean_error.h"

#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {

double MeanEuclideanError(const SurfaceMap& P, const TriangleMesh& target, const Vertices& truth) {
  if (truth.rows() != P.size() || P.size() == 0)
    throw InputError("MeanEuclideanError: " + std::to_string(P.size()) + " mapped points but " +
                     std::to_string(truth.rows()) + " true points");
  double sum = 0.0;
  for (int i = 0; i < P.size(); ++i)
    sum += (P[i].Evaluate(target.V(), target.F()) - truth.row(i)).norm();
  return sum / P.size() / std::sqrt(target.total_area());
}

double MeanEuclideanError(const SurfaceMap& P, const TriangleMesh& target,
                          const std::vector<int>& source_vertices,
                          const std::vector<int>& target_vertices) {
  if (source_vertices.size() != target_vertices.size() || source_vertices.empty())
    throw InputError("MeanEuclideanError: " + std::to_string(source_vertices.size()) +
                     " source and " + std::to_string(target_vertices.size()) + " target vertices");
  double sum = 0.0;
  for (size_t k = 0; k < source_vertices.size(); ++k)
    sum += (P[source_vertices[k]].Evaluate(target.V(), target.F()) -
            target.V().row(target_vertices[k]))
               .norm();
  return sum / source_vertices.size() / std::sqrt(target.total_area());
}

}  // namespace libmatch
