// Mismatch term of one vertex (paper eq. 4, DESIGN §3): β‖PX̃ − Y‖²_X = Σ_i β m_i |y_i − a_i|²,
// a_i = (PX̃)_i the anchor (the vertex's image on the other surface), m_i its lumped mass.
// Residual r = √(2·weight)(y_i − a_i), ½‖r‖² = weight·|y_i − a_i|² with weight = β m_i.
// Also the handle constraint of apps/deform_handles.cc.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace libmatch {

class MismatchResidual {
 public:
  MismatchResidual(const Eigen::Vector3d& anchor, double weight)
      : anchor_(anchor), scale_(std::sqrt(2.0 * weight)) {}

  template <typename T>
  bool operator()(const T* y, T* residual) const {
    for (int k = 0; k < 3; ++k) residual[k] = scale_ * (y[k] - anchor_[k]);
    return true;
  }

  // Residual block on one vertex (3 parameters, 3 residuals).
  static ceres::CostFunction* Create(const Eigen::Vector3d& anchor, double weight) {
    return new ceres::AutoDiffCostFunction<MismatchResidual, 3, 3>(
        new MismatchResidual(anchor, weight));
  }

 private:
  const Eigen::Vector3d anchor_;
  const double scale_;
};

}  // namespace libmatch
