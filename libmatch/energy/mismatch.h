// Mismatch term of one vertex (paper eq. 4, DESIGN §3): β‖PX̃ − Y‖²_X = Σ_i β m_i |y_i − a_i|²,
// a_i = (PX̃)_i the anchor (the vertex's image on the other surface), m_i its lumped mass.
// Residual r = √(2·weight)(y_i − a_i), ½‖r‖² = weight·|y_i − a_i|² with weight = β m_i.
// Also the handle constraint of apps/deform_handles.cc.
//
// Tangential relaxation (beyond the paper; point-to-plane ICP): with n the unit normal of the other
// surface at a_i and d = y_i − a_i, the energy weight·[(n·d)² + τ |d − (n·d) n|²], τ ∈ (0, 1]:
// r = √(2·weight)(√τ d + (1 − √τ)(n·d) n). τ < 1 lets a vertex slide along the other surface
// within one Y-step (the next projection re-anchors it) instead of only by ~gradient/β per outer
// iteration; τ = 1 is the paper's term.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace libmatch {

class MismatchResidual {
 public:
  MismatchResidual(const Eigen::Vector3d& anchor, double weight)
      : MismatchResidual(anchor, weight, Eigen::Vector3d::Zero(), 1.0) {}
  // normal: unit normal n at the anchor; tangential: τ.
  MismatchResidual(const Eigen::Vector3d& anchor, double weight, const Eigen::Vector3d& normal,
                   double tangential)
      : anchor_(anchor),
        normal_(normal),
        scale_(std::sqrt(2.0 * weight)),
        root_tangential_(std::sqrt(tangential)) {}

  template <typename T>
  bool operator()(const T* y, T* residual) const {
    T d[3];
    for (int k = 0; k < 3; ++k) d[k] = y[k] - anchor_[k];
    if (root_tangential_ == 1.0) {
      for (int k = 0; k < 3; ++k) residual[k] = scale_ * d[k];
      return true;
    }
    const T across =
        (1.0 - root_tangential_) * (normal_[0] * d[0] + normal_[1] * d[1] + normal_[2] * d[2]);
    for (int k = 0; k < 3; ++k)
      residual[k] = scale_ * (root_tangential_ * d[k] + across * normal_[k]);
    return true;
  }

  // Residual block on one vertex (3 parameters, 3 residuals).
  static ceres::CostFunction* Create(const Eigen::Vector3d& anchor, double weight) {
    return new ceres::AutoDiffCostFunction<MismatchResidual, 3, 3>(
        new MismatchResidual(anchor, weight));
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& anchor, double weight,
                                     const Eigen::Vector3d& normal, double tangential) {
    return new ceres::AutoDiffCostFunction<MismatchResidual, 3, 3>(
        new MismatchResidual(anchor, weight, normal, tangential));
  }

 private:
  const Eigen::Vector3d anchor_;
  const Eigen::Vector3d normal_;
  const double scale_;
  const double root_tangential_;
};

}  // namespace libmatch
