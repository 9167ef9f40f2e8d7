// The discrete-shell terms W(A, B) with *both* shells as unknowns, for paths in shell space
// (Heeren, Rumpf, Wardetzky, Wirth 2012): on a time-discrete path every interior frame is the
// deformed shell of one step and the rest shell of the next, so the rest geometry is a parameter
// here, not precomputed data as in membrane.h / bending.h (the matcher's fixed-rest terms).
//
// The formulas are those of MembraneResidual (paper eq. 7 in the sum-of-squares form of
// DESIGN §4b) and of the two bendings (eq. 8, 9); at double values both agree with the fixed-rest
// functors to round-off (tests/shell_space). With rest vertices x and deformed vertices y:
//   membrane:  ½‖r‖² = weight · â(x) · W(G(x, y)),      4 residuals, blocks x0 x1 x2 y0 y1 y2
//   bending:   ½ r²  = weight · (c(x) − c(y))² l̂²/d̂(x),  1 residual,  blocks x0 x1 xo0 xo1 y0 y1
//   yo0 yo1
// with c = cos θ (cosine) or the signed dihedral angle θ (Discrete Shells).
// A rest triangle of zero area makes the evaluation fail (Ceres then rejects the trial point, so
// no NaN leaves a solve); a deformed hinge whose triangle is degenerate contributes 0, as in
// DeformationEnergy (deformation_energy.h).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <cmath>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/elastic_params.h"
#include "libmatch/energy/membrane.h"

namespace libmatch {

class MembranePairResidual {
 public:
  static constexpr int kNumResiduals = 4;

  MembranePairResidual(double mu, double lambda, double epsilon, double weight)
      : mu_(mu), lambda_(lambda), epsilon_(epsilon), weight_(weight) {}

  template <typename T>
  bool operator()(const T* x0, const T* x1, const T* x2, const T* y0, const T* y1, const T* y2,
                  T* residuals) const {
    using std::sqrt;
    // Rest metric ĝ, its Cholesky factor L (ĝ = L Lᵀ) and area, as MembraneRest computes them.
    T h11, h12, h22, det_h;
    membrane_internal::EdgeGram(x0, x1, x2, &h11, &h12, &h22, &det_h);
    if (!(det_h > 0.0) || !(h11 > 0.0)) return false;
    const T root_det_h = sqrt(det_h);
    const T area = 0.5 * root_det_h;
    const T l11 = sqrt(h11), l21 = h12 / l11, l22 = root_det_h / l11;
    const T a = 1.0 / l11, b = -l21 / (l11 * l22), c = 1.0 / l22;  // L⁻¹

    T g11, g12, g22, det_g;
    membrane_internal::EdgeGram(y0, y1, y2, &g11, &g12, &g22, &det_g);
    const T s11 = (a * a) * g11;
    const T s12 = a * (b * g11 + c * g12);
    const T s22 = (b * b) * g11 + (2.0 * b * c) * g12 + (c * c) * g22;
    const T d = det_g / det_h;
    const T root_d = det_g > 0.0 ? sqrt(d) : T(0.0);  // zero derivative at a collapsed triangle
    const T shear_scale = sqrt((weight_ * mu_) * area);
    const T root_scale = sqrt((2.0 * weight_ * mu_) * area);
    const T det_scale = sqrt((0.5 * weight_ * lambda_) * area);
    const T denominator = s11 + s22 + 2.0 * root_d;
    const T scale = denominator > 0.0 ? shear_scale / sqrt(denominator) : shear_scale;
    residuals[0] = scale * (s11 - s22);
    residuals[1] = scale * (2.0 * s12);
    if (d >= epsilon_) {
      residuals[2] = root_scale * membrane_internal::SignedRootPhi(T(root_d - 1.0));
      residuals[3] = det_scale * membrane_internal::SignedRootPhi(T(d - 1.0));
    } else {
      const T psi = ExtendedLog(d, epsilon_);
      residuals[2] = -root_scale * sqrt(root_d - 1.0 - 0.5 * psi);
      residuals[3] = -det_scale * sqrt(d - 1.0 - psi);
    }
    return true;
  }

  static ceres::CostFunction* Create(const ElasticParams& params, double weight) {
    return new ceres::AutoDiffCostFunction<MembranePairResidual, kNumResiduals, 3, 3, 3, 3, 3, 3>(
        new MembranePairResidual(params.mu, params.lambda, params.epsilon, weight));
  }

 private:
  const double mu_, lambda_, epsilon_, weight_;
};

class BendingPairResidual {
 public:
  BendingPairResidual(BendingModel model, double weight) : model_(model), weight_(weight) {}

  template <typename T>
  bool operator()(const T* x0, const T* x1, const T* xo0, const T* xo1, const T* y0, const T* y1,
                  const T* yo0, const T* yo1, T* residual) const {
    using bending_internal::Dot;
    using std::sqrt;
    T m0[3], m1[3], rest_edge[3];
    if (!bending_internal::HingeNormals(x0, x1, xo0, xo1, 0.0, 0.0, m0, m1, rest_edge))
      return false;
    const T rest_norm0_sq = Dot(m0, m0), rest_norm1_sq = Dot(m1, m1);
    T n0[3], n1[3], edge[3];
    // Degenerate below kDegenerateAreaRatio of the rest area, as BendingRest's thresholds say.
    const double k2 = kDegenerateAreaRatio * kDegenerateAreaRatio;
    bending_internal::HingeNormals(y0, y1, yo0, yo1, 0.0, 0.0, n0, n1, edge);
    if (!(Dot(n0, n0) > k2 * rest_norm0_sq && Dot(n1, n1) > k2 * rest_norm1_sq)) {
      residual[0] = T(0.0);
      return true;
    }
    const T d = (0.5 * sqrt(rest_norm0_sq) + 0.5 * sqrt(rest_norm1_sq)) / 3.0;
    const T scale = sqrt((2.0 * weight_) * Dot(rest_edge, rest_edge) / d);
    residual[0] = scale * (Shape(m0, m1, rest_edge) - Shape(n0, n1, edge));
    return true;
  }

  static ceres::CostFunction* Create(BendingModel model, double weight) {
    return new ceres::AutoDiffCostFunction<BendingPairResidual, 1, 3, 3, 3, 3, 3, 3, 3, 3>(
        new BendingPairResidual(model, weight));
  }

 private:
  // cos θ or θ of a hinge from its two face normals and its edge.
  template <typename T>
  T Shape(const T* n0, const T* n1, const T* edge) const {
    using bending_internal::Dot;
    using std::atan2;
    using std::sqrt;
    if (model_ == BendingModel::kCosine) return Dot(n0, n1) / sqrt(Dot(n0, n0) * Dot(n1, n1));
    T m[3];
    bending_internal::Cross(n0, n1, m);
    return atan2(Dot(m, edge) / sqrt(Dot(edge, edge)), Dot(n0, n1));
  }

  const BendingModel model_;
  const double weight_;
};

}  // namespace libmatch
