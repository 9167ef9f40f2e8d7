#include "libmatch/energy/bending.h"

#include <Eigen/Geometry>
#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {

BendingRest::BendingRest(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                         const Eigen::Vector3d& o0, const Eigen::Vector3d& o1) {
  const Eigen::Vector3d edge = x1 - x0;
  const Eigen::Vector3d n0 = edge.cross(o0 - x0);
  const Eigen::Vector3d n1 = (-edge).cross(o1 - x1);
  const double norm0 = n0.norm(), norm1 = n1.norm();
  if (!(norm0 > 0.0 && norm1 > 0.0) || !std::isfinite(norm0 + norm1))
    throw InputError("bending: a rest triangle of a hinge has zero area (or non-finite vertices)");
  cos_angle = n0.dot(n1) / (norm0 * norm1);
  angle = std::atan2(n0.cross(n1).dot(edge) / edge.norm(), n0.dot(n1));
  const double d = (0.5 * norm0 + 0.5 * norm1) / 3.0;
  length_sq_over_d = edge.squaredNorm() / d;
  min_norm0_sq = (kDegenerateAreaRatio * norm0) * (kDegenerateAreaRatio * norm0);
  min_norm1_sq = (kDegenerateAreaRatio * norm1) * (kDegenerateAreaRatio * norm1);
}

ceres::CostFunction* CreateBendingResidual(BendingModel model, const BendingRest& rest,
                                           double weight, const char* admissible) {
  if (model == BendingModel::kDiscreteShells)
    return DiscreteShellsBendingResidual::Create(rest, weight, admissible);
  return CosineBendingResidual::Create(rest, weight, admissible);
}

}  // namespace libmatch
