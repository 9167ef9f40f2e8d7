// Fold penalty of one deformed triangle — beyond the paper, whose §7 notes that the elastic energy
// cannot see orientation (det G ≥ 0, membrane.h), so a triangle folded flat onto the target costs
// W_def no more than an unfolded one.
//
// With n = (y1 − y0) × (y2 − y0) (|n| = 2a, a the deformed area) and ñ the unit normal of the
// target where the triangle projects (fixed during a deformation step; eval/distortion.h,
// MappedTriangleNormals), s = ⟨n, ñ⟩ / (2â) is the triangle's signed area ratio along the target:
// 1 for an undistorted triangle lying on the target, ≤ 0 for one folded over or collapsed. Then
//   term = weight · â · max(0, margin − s)²,   residual r = √(2·weight·â) · max(0, margin − s),
// ½ r² = term: zero for triangles facing the target's way with s ≥ margin, C¹ at s = margin, and
// polynomial in Y (no normalisation), so it is defined for collapsed triangles too.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace libmatch {

class FoldPenaltyResidual {
 public:
  // rest_area: â; target_normal: ñ (unit); margin: the signed area ratio below which the term acts.
  FoldPenaltyResidual(double rest_area, const Eigen::Vector3d& target_normal, double margin,
                      double weight)
      : normal_(target_normal / (2.0 * rest_area)),
        margin_(margin),
        scale_(std::sqrt(2.0 * weight * rest_area)) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* y2, T* residual) const {
    const T e1[3] = {y1[0] - y0[0], y1[1] - y0[1], y1[2] - y0[2]};
    const T e2[3] = {y2[0] - y0[0], y2[1] - y0[1], y2[2] - y0[2]};
    const T signed_ratio = normal_[0] * (e1[1] * e2[2] - e1[2] * e2[1]) +
                           normal_[1] * (e1[2] * e2[0] - e1[0] * e2[2]) +
                           normal_[2] * (e1[0] * e2[1] - e1[1] * e2[0]);
    const T shortfall = margin_ - signed_ratio;
    residual[0] = shortfall > 0.0 ? T(scale_ * shortfall) : T(0.0);
    return true;
  }

  // Residual block on the triangle's three vertices (3 parameters each), 1 residual.
  static ceres::CostFunction* Create(double rest_area, const Eigen::Vector3d& target_normal,
                                     double margin, double weight) {
    return new ceres::AutoDiffCostFunction<FoldPenaltyResidual, 1, 3, 3, 3>(
        new FoldPenaltyResidual(rest_area, target_normal, margin, weight));
  }

 private:
  const Eigen::Vector3d normal_;  // ñ / (2â)
  const double margin_;
  const double scale_;
};

}  // namespace libmatch
