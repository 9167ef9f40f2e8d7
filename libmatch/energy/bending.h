// Bending energy of one hinge (interior edge e = t ∩ t′), paper eq. 8 and 9, DESIGN §3.
//
// Hinge vertices (libmatch::Hinge): the edge v0→v1, opp0 completing face t = (v0, v1, opp0) and
// opp1 completing t′ = (v1, v0, opp1). Normals n_t = (y1 − y0) × (o0 − y0),
// n_t′ = (y0 − y1) × (o1 − y1): consistently oriented for a consistently oriented mesh.
//   cosine (eq. 9):          term = weight · (cos θ̂ − cos θ)² l̂²/d̂,  cos θ = ⟨n_t,
//   n_t′⟩/(|n_t||n_t′|) Discrete Shells (eq. 8): term = weight · (θ̂ − θ)² l̂²/d̂,
//                            θ = atan2(⟨n_t × n_t′, ê⟩, ⟨n_t, n_t′⟩) the signed dihedral angle
// with l̂ the rest edge length and d̂ = (â_t + â_t′)/3. One residual r, ½ r² = term.
//
// Admissible-edge mask (paper §5.2): the term counts only while both deformed triangles are
// non-degenerate, i.e. |n| > kDegenerateAreaRatio · |n̂| for each (area ratio above 1e-10).
// Two ways to apply it:
//  - with an `admissible` flag (a char the caller owns and refreshes, e.g. after each solver
//    iteration as the paper does; DeformationStep's solvers do this): flag 0 → residual 0 with a
//    zero derivative; flag 1 → the term, and the evaluation fails (returns false, so Ceres rejects
//    the trial point) if a triangle is degenerate there. The energy stays continuous while the
//    mask is fixed, which the line searches and trust-region tests rely on.
//  - without a flag (nullptr, the default): the geometric test is made at every evaluation and a
//    degenerate hinge contributes 0. Simple, but the energy jumps where a triangle collapses.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

#include "libmatch/energy/elastic_params.h"

namespace libmatch {

// A deformed triangle is degenerate (numerically zero area) below this fraction of its rest area.
constexpr double kDegenerateAreaRatio = 1e-10;

struct BendingRest {
  // Rest positions of the hinge's vertices (edge x0→x1, opposite vertices o0, o1).
  // Throws InputError if either rest triangle has zero area.
  BendingRest(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, const Eigen::Vector3d& o0,
              const Eigen::Vector3d& o1);
  double cos_angle;         // cos θ̂
  double angle;             // θ̂ (signed dihedral angle)
  double length_sq_over_d;  // l̂²/d̂
  double min_norm0_sq;      // (kDegenerateAreaRatio·|n̂_t|)²: admissibility thresholds
  double min_norm1_sq;
};

namespace bending_internal {

template <typename T>
void Cross(const T* a, const T* b, T* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

template <typename T>
T Dot(const T* a, const T* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Unnormalised normals of both faces and the edge vector; false if a face is degenerate.
template <typename T>
bool HingeNormals(const T* y0, const T* y1, const T* o0, const T* o1, double min0_sq,
                  double min1_sq, T* n0, T* n1, T* edge) {
  const T a[3] = {o0[0] - y0[0], o0[1] - y0[1], o0[2] - y0[2]};
  const T b[3] = {o1[0] - y1[0], o1[1] - y1[1], o1[2] - y1[2]};
  for (int k = 0; k < 3; ++k) edge[k] = y1[k] - y0[k];
  const T back[3] = {-edge[0], -edge[1], -edge[2]};
  Cross(edge, a, n0);
  Cross(back, b, n1);
  return Dot(n0, n0) > min0_sq && Dot(n1, n1) > min1_sq;
}

// The part both residuals share: the mask and the degeneracy test. Returns true when the hinge
// contributes (normals and edge filled in); otherwise sets the residual to 0 and *ok to the
// evaluation's result (a degenerate hinge marked admissible fails).
template <typename T>
bool ActiveHinge(const BendingRest& rest, const char* admissible, const T* y0, const T* y1,
                 const T* o0, const T* o1, T* n0, T* n1, T* edge, T* residual, bool* ok) {
  *ok = true;
  if (admissible != nullptr && !*admissible) {
    residual[0] = T(0.0);  // masked out
    return false;
  }
  if (!HingeNormals(y0, y1, o0, o1, rest.min_norm0_sq, rest.min_norm1_sq, n0, n1, edge)) {
    residual[0] = T(0.0);  // degenerate here
    *ok = admissible == nullptr;
    return false;
  }
  return true;
}

// The cosine residual scale·(cos θ̂ − cos θ) from the (unnormalised) face normals.
template <typename T>
T CosineFromNormals(const BendingRest& rest, double scale, const T* n0, const T* n1) {
  using std::sqrt;
  const T cos_angle = Dot(n0, n1) / sqrt(Dot(n0, n0) * Dot(n1, n1));
  return scale * (rest.cos_angle - cos_angle);
}

// The two residuals given the scale √(2·weight·l̂²/d̂) (shared by the functors below).
template <typename T>
bool CosineResidual(const BendingRest& rest, double scale, const char* admissible, const T* y0,
                    const T* y1, const T* o0, const T* o1, T* residual) {
  T n0[3], n1[3], edge[3];
  bool ok;
  if (!ActiveHinge(rest, admissible, y0, y1, o0, o1, n0, n1, edge, residual, &ok)) return ok;
  residual[0] = CosineFromNormals(rest, scale, n0, n1);
  return true;
}

// CosineResidual with its Jacobian (jacobians[k]: 1×3, ∂r/∂ of y0, y1, o0, o1; null = not
// needed) by the chain rule through the normals: autodiff with 6 derivatives for r(n0, n1), the
// cross products by hand. The residual is bit for bit autodiff's on the 12 coordinates (same value
// arithmetic), the Jacobian equal to round-off.
inline bool CosineResidualWithJacobian(const BendingRest& rest, double scale,
                                       const char* admissible, const double* y0, const double* y1,
                                       const double* o0, const double* o1, double* residual,
                                       double** jacobians) {
  double n0[3], n1[3], edge[3];
  bool ok;
  const bool active = ActiveHinge(rest, admissible, y0, y1, o0, o1, n0, n1, edge, residual, &ok);
  if (!active) {  // residual 0 with a zero derivative (or a failed evaluation)
    for (int k = 0; k < 4; ++k)
      if (jacobians[k] != nullptr) jacobians[k][0] = jacobians[k][1] = jacobians[k][2] = 0.0;
    return ok;
  }
  using Jet6 = ceres::Jet<double, 6>;
  Jet6 m0[3], m1[3];
  for (int c = 0; c < 3; ++c) m0[c] = Jet6(n0[c], c), m1[c] = Jet6(n1[c], 3 + c);
  const Jet6 r = CosineFromNormals(rest, scale, m0, m1);
  residual[0] = r.a;
  // n0 = edge × a (a = o0 − y0), n1 = (−edge) × b (b = o1 − y1); for n = u × w with g = ∂r/∂n:
  // ∂r/∂u = w × g, ∂r/∂w = g × u.
  const double g0[3] = {r.v[0], r.v[1], r.v[2]}, g1[3] = {r.v[3], r.v[4], r.v[5]};
  const double a[3] = {o0[0] - y0[0], o0[1] - y0[1], o0[2] - y0[2]};
  const double b[3] = {o1[0] - y1[0], o1[1] - y1[1], o1[2] - y1[2]};
  const double back[3] = {-edge[0], -edge[1], -edge[2]};
  double a_g0[3], b_g1[3], d_a[3], d_b[3];
  Cross(a, g0, a_g0);
  Cross(b, g1, b_g1);
  Cross(g0, edge, d_a);
  Cross(g1, back, d_b);
  for (int c = 0; c < 3; ++c) {
    const double d_edge = a_g0[c] - b_g1[c];
    if (jacobians[0] != nullptr) jacobians[0][c] = -d_edge - d_a[c];
    if (jacobians[1] != nullptr) jacobians[1][c] = d_edge - d_b[c];
    if (jacobians[2] != nullptr) jacobians[2][c] = d_a[c];
    if (jacobians[3] != nullptr) jacobians[3][c] = d_b[c];
  }
  return true;
}

template <typename T>
bool DiscreteShellsResidual(const BendingRest& rest, double scale, const char* admissible,
                            const T* y0, const T* y1, const T* o0, const T* o1, T* residual) {
  using std::atan2;
  using std::sqrt;
  T n0[3], n1[3], edge[3];
  bool ok;
  if (!ActiveHinge(rest, admissible, y0, y1, o0, o1, n0, n1, edge, residual, &ok)) return ok;
  T m[3];
  Cross(n0, n1, m);
  const T angle = atan2(Dot(m, edge) / sqrt(Dot(edge, edge)), Dot(n0, n1));
  residual[0] = scale * (rest.angle - angle);
  return true;
}

inline double BendingScale(const BendingRest& rest, double weight) {
  return std::sqrt(2.0 * weight * rest.length_sq_over_d);
}

}  // namespace bending_internal

// Cosine bending (eq. 9): residual blocks y0, y1, o0, o1 (3 each), 1 residual.
class CosineBendingResidual {
 public:
  CosineBendingResidual(const BendingRest& rest, double weight, const char* admissible = nullptr)
      : rest_(rest),
        scale_(bending_internal::BendingScale(rest, weight)),
        admissible_(admissible) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* o0, const T* o1, T* residual) const {
    return bending_internal::CosineResidual(rest_, scale_, admissible_, y0, y1, o0, o1, residual);
  }

  static ceres::CostFunction* Create(const BendingRest& rest, double weight,
                                     const char* admissible = nullptr) {
    return new ceres::AutoDiffCostFunction<CosineBendingResidual, 1, 3, 3, 3, 3>(
        new CosineBendingResidual(rest, weight, admissible));
  }

 private:
  const BendingRest rest_;
  const double scale_;
  const char* const admissible_;
};

// Discrete Shells bending (eq. 8): same blocks; jumps by 2π·scale when θ passes ±π.
class DiscreteShellsBendingResidual {
 public:
  DiscreteShellsBendingResidual(const BendingRest& rest, double weight,
                                const char* admissible = nullptr)
      : rest_(rest),
        scale_(bending_internal::BendingScale(rest, weight)),
        admissible_(admissible) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* o0, const T* o1, T* residual) const {
    return bending_internal::DiscreteShellsResidual(rest_, scale_, admissible_, y0, y1, o0, o1,
                                                    residual);
  }

  static ceres::CostFunction* Create(const BendingRest& rest, double weight,
                                     const char* admissible = nullptr) {
    return new ceres::AutoDiffCostFunction<DiscreteShellsBendingResidual, 1, 3, 3, 3, 3>(
        new DiscreteShellsBendingResidual(rest, weight, admissible));
  }

 private:
  const BendingRest rest_;
  const double scale_;
  const char* const admissible_;
};

// Either model, chosen at run time: one functor type for tables that hold both (shell_energy.h).
class BendingResidual {
 public:
  BendingResidual(BendingModel model, const BendingRest& rest, double weight,
                  const char* admissible = nullptr)
      : model_(model),
        rest_(rest),
        scale_(bending_internal::BendingScale(rest, weight)),
        admissible_(admissible) {}

  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* o0, const T* o1, T* residual) const {
    if (model_ == BendingModel::kDiscreteShells)
      return bending_internal::DiscreteShellsResidual(rest_, scale_, admissible_, y0, y1, o0, o1,
                                                      residual);
    return bending_internal::CosineResidual(rest_, scale_, admissible_, y0, y1, o0, o1, residual);
  }

  // The residual and its Jacobian (as bending_internal::CosineResidualWithJacobian for the cosine
  // model, autodiff for Discrete Shells).
  bool EvaluateWithJacobian(const double* y0, const double* y1, const double* o0, const double* o1,
                            double* residual, double** jacobians) const {
    if (model_ == BendingModel::kDiscreteShells) {
      const double* blocks[4] = {y0, y1, o0, o1};
      return ceres::internal::AutoDifferentiate<1,
                                                ceres::internal::ParameterDims<false, 3, 3, 3, 3>>(
          *this, blocks, 1, residual, jacobians);
    }
    return bending_internal::CosineResidualWithJacobian(rest_, scale_, admissible_, y0, y1, o0, o1,
                                                        residual, jacobians);
  }

  static ceres::CostFunction* Create(BendingModel model, const BendingRest& rest, double weight,
                                     const char* admissible = nullptr) {
    return new ceres::AutoDiffCostFunction<BendingResidual, 1, 3, 3, 3, 3>(
        new BendingResidual(model, rest, weight, admissible));
  }

 private:
  const BendingModel model_;
  const BendingRest rest_;
  const double scale_;
  const char* const admissible_;
};

// The residual of `model` for one hinge (4 blocks of 3, 1 residual).
ceres::CostFunction* CreateBendingResidual(BendingModel model, const BendingRest& rest,
                                           double weight, const char* admissible = nullptr);

}  // namespace libmatch
