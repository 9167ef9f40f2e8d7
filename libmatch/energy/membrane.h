// Nonlinear membrane energy of one triangle (paper eq. 7, DESIGN §3), in two exact forms.
//
// Rest vertices x0,x1,x2, deformed y0,y1,y2, edges E1 = v1 − v0, E2 = v2 − v0,
// g = [E1 E2]ᵀ[E1 E2] (2×2), G = ĝ⁻¹ g. With ψ the extended logarithm (log_extension.h):
//   W(G) = μ/2 tr G + λ/4 det G − (μ/2 + λ/4) ψ(det G) − μ − λ/4,   term = weight · â · W(G).
//
// (a) MembraneEnergy: the scalar form above, for first-order (gradient) solvers.
// (b) MembraneResidual: the same value as a sum of squares (DESIGN §4b), for Gauss–Newton / LM.
//     With S = L⁻¹ g L⁻ᵀ (ĝ = L Lᵀ), d = det S = det G, φ(x) = x − 1 − log x:
//       W = μ/2 ‖(S₁₁ − S₂₂, 2S₁₂)‖² / (tr S + 2√d) + μ φ(√d) + λ/4 φ(d),
//     where, below ε, log √d → ψ(d)/2 and log d → ψ(d). Four residuals r with ½‖r‖² = term
//     (Ceres' convention): the shear 2-vector scaled by √(μ/2)/√(tr S + 2√d), and
//     sign(x − 1)·√φ(x) for x = √d (scaled √μ) and x = d (scaled √(λ/4)), all times √(2·weight·â).
//     Near x = 1 the signed root is u·√(φ/u²), u = x − 1, with φ/u² from its Taylor series, so the
//     residual is smooth (and autodiff finite) at the rest state. At an exactly collapsed triangle
//     (det g = 0) √d is not differentiable; there its derivative is taken as 0 (a subgradient), so
//     the residuals and their Jacobian stay finite.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/autodiff_first_order_function.h>

#include <Eigen/Core>
#include <cmath>

#include "libmatch/energy/elastic_params.h"
#include "libmatch/energy/log_extension.h"

namespace libmatch {

// Rest data shared by both forms; throws InputError for a rest triangle of zero area.
struct MembraneRest {
  MembraneRest(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2);
  double area;                    // â
  double ginv11, ginv12, ginv22;  // ĝ⁻¹ (symmetric)
  double det_ginv;                // 1 / det ĝ
  double linv11, linv21, linv22;  // L⁻¹, lower triangular, ĝ = L Lᵀ
};

namespace membrane_internal {

template <typename T>
void EdgeGram(const T* y0, const T* y1, const T* y2, T* g11, T* g12, T* g22, T* det_g) {
  const T e1[3] = {y1[0] - y0[0], y1[1] - y0[1], y1[2] - y0[2]};
  const T e2[3] = {y2[0] - y0[0], y2[1] - y0[1], y2[2] - y0[2]};
  *g11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  *g12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  *g22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  // det g = |E1 × E2|² (Lagrange's identity), computed without cancellation and never < 0.
  const T n0 = e1[1] * e2[2] - e1[2] * e2[1];
  const T n1 = e1[2] * e2[0] - e1[0] * e2[2];
  const T n2 = e1[0] * e2[1] - e1[1] * e2[0];
  *det_g = n0 * n0 + n1 * n1 + n2 * n2;
}

// u·√(φ(1+u)/u²) = sign(u)·√φ(1+u) for φ(x) = x − 1 − log x, smooth through u = 0.
template <typename T>
T SignedRootPhi(const T& u) {
  using std::abs;
  using std::log1p;
  using std::sqrt;
  if (abs(u) < 1e-2) {
    // φ(1+u)/u² = Σ_{k≥0} (−1)^k u^k/(k+2); terms to u⁸ leave a relative error < 1e-17.
    T h = T(1.0 / 10.0);                                                           // k = 8
    for (int k = 7; k >= 0; --k) h = u * h + (k % 2 == 0 ? 1.0 : -1.0) / (k + 2);  // Horner
    return u * sqrt(h);
  }
  const T phi = u - log1p(u);
  return u > 0.0 ? sqrt(phi) : -sqrt(phi);
}

}  // namespace membrane_internal

// (a) Scalar form. Parameters: y = (y0, y1, y2) as 9 contiguous values.
class MembraneEnergy {
 public:
  MembraneEnergy(const MembraneRest& rest, double mu, double lambda, double epsilon, double weight)
      : rest_(rest), mu_(mu), lambda_(lambda), epsilon_(epsilon), weight_(weight) {}

  template <typename T>
  bool operator()(const T* y, T* energy) const {
    T g11, g12, g22, det_g;
    membrane_internal::EdgeGram(y, y + 3, y + 6, &g11, &g12, &g22, &det_g);
    const T trace = rest_.ginv11 * g11 + 2.0 * rest_.ginv12 * g12 + rest_.ginv22 * g22;
    const T det = det_g * rest_.det_ginv;
    const T density = (0.5 * mu_) * trace + (0.25 * lambda_) * det -
                      (0.5 * mu_ + 0.25 * lambda_) * ExtendedLog(det, epsilon_) -
                      (mu_ + 0.25 * lambda_);
    *energy = (weight_ * rest_.area) * density;
    return true;
  }

  // The term as a ceres::FirstOrderFunction of the 9 coordinates (y0, y1, y2).
  static ceres::FirstOrderFunction* Create(const MembraneRest& rest, const ElasticParams& params,
                                           double weight) {
    return new ceres::AutoDiffFirstOrderFunction<MembraneEnergy, 9>(
        new MembraneEnergy(rest, params.mu, params.lambda, params.epsilon, weight));
  }

  const MembraneRest& rest() const { return rest_; }

 private:
  const MembraneRest rest_;
  const double mu_, lambda_, epsilon_, weight_;
};

// (b) Residual form: 4 residuals, parameter blocks y0, y1, y2 (3 each).
class MembraneResidual {
 public:
  static constexpr int kNumResiduals = 4;

  MembraneResidual(const MembraneRest& rest, double mu, double lambda, double epsilon,
                   double weight)
      : rest_(rest),
        epsilon_(epsilon),
        shear_scale_(std::sqrt(2.0 * weight * rest.area * 0.5 * mu)),
        root_scale_(std::sqrt(2.0 * weight * rest.area * mu)),
        det_scale_(std::sqrt(2.0 * weight * rest.area * 0.25 * lambda)) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* y2, T* residuals) const {
    T g11, g12, g22, det_g;
    membrane_internal::EdgeGram(y0, y1, y2, &g11, &g12, &g22, &det_g);
    return FromGram(g11, g12, g22, det_g, residuals);
  }

  // The residuals and their Jacobian (jacobians[k]: 4×3 row-major, ∂r/∂y_k; null = not needed)
  // by the chain rule through the Gram entries (g11, g12, g22, det g), on which alone W depends:
  // autodiff with 4 derivatives for r(g), the 4×9 derivative of g by hand. The residuals are bit
  // for bit those of autodiff on y (same value arithmetic), the Jacobian equal to round-off at a
  // third of its cost.
  bool EvaluateWithJacobian(const double* y0, const double* y1, const double* y2, double* residuals,
                            double** jacobians) const {
    using Jet4 = ceres::Jet<double, 4>;
    const double e1[3] = {y1[0] - y0[0], y1[1] - y0[1], y1[2] - y0[2]};
    const double e2[3] = {y2[0] - y0[0], y2[1] - y0[1], y2[2] - y0[2]};
    double g11, g12, g22, det_g;
    membrane_internal::EdgeGram(y0, y1, y2, &g11, &g12, &g22, &det_g);
    Jet4 r[kNumResiduals];
    if (!FromGram(Jet4(g11, 0), Jet4(g12, 1), Jet4(g22, 2), Jet4(det_g, 3), r)) return false;
    // ∂g/∂e1 and ∂g/∂e2 (rows g11, g12, g22, det g): det g = |n|², n = e1 × e2.
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    double d1[4][3], d2[4][3];
    for (int c = 0; c < 3; ++c) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      d1[0][c] = 2.0 * e1[c], d1[1][c] = e2[c], d1[2][c] = 0.0;
      d1[3][c] = 2.0 * (e2[a] * n[b] - e2[b] * n[a]);  // 2 (e2 × n)
      d2[0][c] = 0.0, d2[1][c] = e1[c], d2[2][c] = 2.0 * e2[c];
      d2[3][c] = 2.0 * (n[a] * e1[b] - n[b] * e1[a]);  // 2 (n × e1)
    }
    for (int i = 0; i < kNumResiduals; ++i) {
      residuals[i] = r[i].a;
      for (int c = 0; c < 3; ++c) {
        double de1 = 0.0, de2 = 0.0;
        for (int j = 0; j < 4; ++j) de1 += r[i].v[j] * d1[j][c], de2 += r[i].v[j] * d2[j][c];
        if (jacobians[0] != nullptr) jacobians[0][3 * i + c] = -(de1 + de2);
        if (jacobians[1] != nullptr) jacobians[1][3 * i + c] = de1;
        if (jacobians[2] != nullptr) jacobians[2][3 * i + c] = de2;
      }
    }
    return true;
  }

  static ceres::CostFunction* Create(const MembraneRest& rest, const ElasticParams& params,
                                     double weight) {
    return new ceres::AutoDiffCostFunction<MembraneResidual, kNumResiduals, 3, 3, 3>(
        new MembraneResidual(rest, params.mu, params.lambda, params.epsilon, weight));
  }

 private:
  // The residuals from the Gram entries of the deformed edges (membrane_internal::EdgeGram).
  template <typename T>
  bool FromGram(const T& g11, const T& g12, const T& g22, const T& det_g, T* residuals) const {
    using std::sqrt;
    const double a = rest_.linv11, b = rest_.linv21, c = rest_.linv22;
    const T s11 = (a * a) * g11;
    const T s12 = a * (b * g11 + c * g12);
    const T s22 = (b * b) * g11 + (2.0 * b * c) * g12 + (c * c) * g22;
    const T d = det_g * rest_.det_ginv;
    // √d with a zero derivative at an exactly collapsed triangle (where √ has none).
    const T root_d = det_g > 0.0 ? sqrt(d) : T(0.0);
    const T denominator = s11 + s22 + 2.0 * root_d;
    if (denominator > 0.0) {
      const T scale = shear_scale_ / sqrt(denominator);
      residuals[0] = scale * (s11 - s22);
      residuals[1] = scale * (2.0 * s12);
    } else {  // all three vertices coincide: S = 0, the shear vector and its gradient vanish
      residuals[0] = shear_scale_ * (s11 - s22);
      residuals[1] = shear_scale_ * (2.0 * s12);
    }
    if (d >= epsilon_) {
      residuals[2] = root_scale_ * membrane_internal::SignedRootPhi(T(root_d - 1.0));
      residuals[3] = det_scale_ * membrane_internal::SignedRootPhi(T(d - 1.0));
    } else {  // extension: both φ parts are > 0 here (ε < 1/e) and x < 1, so the sign is −
      const T psi = ExtendedLog(d, epsilon_);
      residuals[2] = -root_scale_ * sqrt(root_d - 1.0 - 0.5 * psi);
      residuals[3] = -det_scale_ * sqrt(d - 1.0 - psi);
    }
    return true;
  }

  const MembraneRest rest_;
  const double epsilon_;
  const double shear_scale_, root_scale_, det_scale_;
};

}  // namespace libmatch
