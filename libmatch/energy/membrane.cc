#include "libmatch/energy/membrane.h"

#include <Eigen/Geometry>
#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {

MembraneRest::MembraneRest(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                           const Eigen::Vector3d& x2) {
  const Eigen::Vector3d e1 = x1 - x0, e2 = x2 - x0;
  const double g11 = e1.squaredNorm(), g12 = e1.dot(e2), g22 = e2.squaredNorm();
  const double det = e1.cross(e2).squaredNorm();  // = g11 g22 − g12², without cancellation
  area = 0.5 * std::sqrt(det);
  if (!(det > 0.0) || !std::isfinite(det))
    throw InputError("membrane: rest triangle has zero area (or non-finite vertices)");
  ginv11 = g22 / det;
  ginv12 = -g12 / det;
  ginv22 = g11 / det;
  det_ginv = 1.0 / det;
  // ĝ = L Lᵀ with L = [[l11, 0], [l21, l22]]; invert the 2×2 lower-triangular factor.
  const double l11 = std::sqrt(g11), l21 = g12 / l11, l22 = std::sqrt(det) / l11;
  linv11 = 1.0 / l11;
  linv21 = -l21 / (l11 * l22);
  linv22 = 1.0 / l22;
}

}  // namespace libmatch
