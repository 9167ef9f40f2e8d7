// Reversibility term of one row of Q (paper eq. 6, DESIGN §3): γ̃‖QY − X̃‖²_X̃ =
// Σ_j γ̃ m̃_j |b_j0 y_a + b_j1 y_b + b_j2 y_c − x̃_j|², where row j of Q is the surface point
// (face (a, b, c) of the mesh Y deforms, barycentrics b_j) of vertex j of the other mesh and
// x̃_j that vertex's position. The row couples three vertices of Y. The mirror term γ‖PỸ − X‖²_X
// of the Ỹ-step is the same residual with the meshes swapped.
// Residual r = √(2·weight)(Σ_k b_k y_k − x̃_j), ½‖r‖² = weight·|…|², weight = γ̃ m̃_j.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace libmatch {

class ReversibilityResidual {
 public:
  ReversibilityResidual(const Eigen::Vector3d& bary, const Eigen::Vector3d& target, double weight)
      : bary_(bary), target_(target), scale_(std::sqrt(2.0 * weight)) {}

  template <typename T>
  bool operator()(const T* ya, const T* yb, const T* yc, T* residual) const {
    for (int k = 0; k < 3; ++k)
      residual[k] = scale_ * (bary_[0] * ya[k] + bary_[1] * yb[k] + bary_[2] * yc[k] - target_[k]);
    return true;
  }

  // Residual block on the three vertices of the row's face (3 × 3 parameters, 3 residuals).
  static ceres::CostFunction* Create(const Eigen::Vector3d& bary, const Eigen::Vector3d& target,
                                     double weight) {
    return new ceres::AutoDiffCostFunction<ReversibilityResidual, 3, 3, 3, 3>(
        new ReversibilityResidual(bary, target, weight));
  }

 private:
  const Eigen::Vector3d bary_;
  const Eigen::Vector3d target_;
  const double scale_;
};

}  // namespace libmatch
