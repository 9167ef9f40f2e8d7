// Curvature alignment of one deformed vertex — beyond the paper: the curvature feature channel
// (MatcherOptions::curvature_feature_weight, projector.h) acting on the deformation step instead
// of (or besides) the projection, so that the smooth deformation carries the alignment
// (MatcherOptions::curvature_alignment_weight, docs/nonisometric.md).
//
// With a_i = (PX̃)_i the vertex's anchor on the other surface, H̃ the other surface's feature
// (curvature_feature.h), h_i = H̃(a_i), g_i the gradient of the linear interpolant of H̃ on the
// face of a_i (a tangent vector of that face) and H_i the vertex's own feature, the linear model
// H̃(y) ≈ h_i + g_i·(y − a_i) gives the energy κ m_i (h_i + g_i·(y_i − a_i) − H_i)². The model holds
// only near a_i, so it is written as a 1-D anchor along ĝ = g/|g| with the slide
// s_i = −(h_i − H_i)/|g_i| clamped to ±ρ (the caller's clamp):
//   term = weight·(ĝ·(y_i − a_i) − s_i)²,  weight = κ m_i |g_i|²,
//   residual r = √(2·weight)·(ĝ·(y_i − a_i) − s_i),  ½r² = term,
// which is the linear model's term exactly while s_i is unclamped.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace libmatch {

class CurvatureAlignmentResidual {
 public:
  // anchor: a_i; direction: ĝ_i (unit); slide: s_i; weight: κ m_i |g_i|².
  CurvatureAlignmentResidual(const Eigen::Vector3d& anchor, const Eigen::Vector3d& direction,
                             double slide, double weight)
      : anchor_(anchor), direction_(direction), slide_(slide), scale_(std::sqrt(2.0 * weight)) {}

  template <typename T>
  bool operator()(const T* y, T* residual) const {
    const T along = direction_[0] * (y[0] - anchor_[0]) + direction_[1] * (y[1] - anchor_[1]) +
                    direction_[2] * (y[2] - anchor_[2]);
    residual[0] = scale_ * (along - slide_);
    return true;
  }

  // Residual block on one vertex (3 parameters), 1 residual.
  static ceres::CostFunction* Create(const Eigen::Vector3d& anchor,
                                     const Eigen::Vector3d& direction, double slide,
                                     double weight) {
    return new ceres::AutoDiffCostFunction<CurvatureAlignmentResidual, 1, 3>(
        new CurvatureAlignmentResidual(anchor, direction, slide, weight));
  }

 private:
  const Eigen::Vector3d anchor_;
  const Eigen::Vector3d direction_;
  const double slide_;
  const double scale_;
};

}  // namespace libmatch
