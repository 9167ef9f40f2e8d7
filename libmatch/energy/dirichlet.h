// Dirichlet energy of one triangle: the deformation energy of the harmonic model, the peer
// baseline of the paper (RHM: Ezuz, Solomon, Ben-Chen, "Reversible Harmonic Maps between Discrete
// Surfaces", TOG 2019), used in place of W_def by `energy.model: harmonic`.
//
// For the piecewise-linear map X → Y, E_D(X, Y) = ½ ∫_S |dΦ|² = Σ_t â_t · ½ tr G_t, with
// G = ĝ⁻¹ g as in membrane.h. Summed over the mesh this is the cotangent formula
//   E_D = ½ Σ_e w_e |y_i − y_j|²,  w_e = ½ (cot α_e + cot β_e)
// (α_e, β_e the rest angles opposite edge e). The per-edge form is not a sum of squares where a
// weight is negative (an edge opposite two large obtuse angles); the per-triangle form always is:
// tr G = ‖J‖²_F with J = [E1 E2] L⁻ᵀ (ĝ = L Lᵀ, 3×2), the Jacobian of the map in an orthonormal
// frame of the rest triangle. So one residual block per triangle, six residuals linear in Y:
//   r = √(weight · â) · vec(J),  ½‖r‖² = weight · â · ½ tr G.
// E_D is not zero at rest (it is the area for an isometry) and not rigid-motion invariant in the
// sense of W_def's zero set — it is a quadratic that only penalises stretching, never compression,
// so it does not keep triangles from collapsing (which the elastic model's barrier does).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <cmath>

#include "libmatch/energy/membrane.h"

namespace libmatch {

// Residual form: parameter blocks y0, y1, y2 (3 each), 6 residuals (the two columns of J).
class DirichletResidual {
 public:
  static constexpr int kNumResiduals = 6;

  // rest: the rest triangle (its L⁻¹ factor and area); weight: the term's weight.
  DirichletResidual(const MembraneRest& rest, double weight)
      : linv11_(rest.linv11),
        linv21_(rest.linv21),
        linv22_(rest.linv22),
        scale_(std::sqrt(weight * rest.area)) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* y2, T* residuals) const {
    // L⁻ᵀ = [[l11, l21], [0, l22]] (entries of L⁻¹): J = [l11·E1, l21·E1 + l22·E2].
    for (int k = 0; k < 3; ++k) {
      const T e1 = y1[k] - y0[k], e2 = y2[k] - y0[k];
      residuals[k] = scale_ * (linv11_ * e1);
      residuals[3 + k] = scale_ * (linv21_ * e1 + linv22_ * e2);
    }
    return true;
  }

  static ceres::CostFunction* Create(const MembraneRest& rest, double weight) {
    return new ceres::AutoDiffCostFunction<DirichletResidual, kNumResiduals, 3, 3, 3>(
        new DirichletResidual(rest, weight));
  }

 private:
  const double linv11_, linv21_, linv22_;
  const double scale_;
};

}  // namespace libmatch
