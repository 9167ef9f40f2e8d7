// Internal to the projection module: one projection problem written as plain closest points in
// R^D. A face t of F is the triangle with corners (√w0·X0_j, √w1·X1_j) ∈ R^6 (D = 6) or X0_j ∈ R^3
// (D = 3, w0 = 1), a row is the point (√w0·p_i, √w1·q_i), so that the squared distance is exactly
// w0·|b·X0_t − p_i|² + w1·|b·X1_t − q_i|² (DESIGN §4). D = 4 and D = 7 append one scalar feature
// channel (projector.h FeatureChannel): corner coordinate √κ·h_j, row coordinate √κ·s_i, adding
// κ·|b·h_t − s_i|². Shared by the pruned search and the brute-force oracle, so both evaluate every
// face with the very same arithmetic.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/projection/closest_point_simplex.h"

namespace libmatch::internal {

// Per-face axis-aligned boxes of positions X (#V×3) on faces F: #F×6, (min xyz, max xyz).
using FaceBoxes = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
FaceBoxes ComputeFaceBoxes(const Faces& F, const Vertices& X);

// Per-face ranges [min, max] of a per-vertex scalar h (#V) over each face's three corners: #F×2.
// b·h_t lies in the range of face t for every barycentric b, so κ·(gap from s to the range)² is a
// lower bound of the feature term κ·|b·h_t − s|² on that face.
using FeatureRanges = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
FeatureRanges ComputeFeatureRanges(const Faces& F, const Eigen::VectorXd& h);

// Squared distance from the scalar s to the range [lo, hi] (0 inside).
inline double SquaredDistanceToRange(double s, double lo, double hi) {
  const double gap = std::max(0.0, std::max(lo - s, s - hi));
  return gap * gap;
}

// Squared distance from point x to the box [lo, hi] (0 inside).
inline double SquaredDistanceToBox(const double* x, const double* lo, const double* hi) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - x[k], above = x[k] - hi[k];
    const double gap = std::max(0.0, std::max(below, above));
    d2 += gap * gap;
  }
  return d2;
}

template <int D>
struct JointMesh {
  static_assert(D == 3 || D == 4 || D == 6 || D == 7,
                "a joint mesh is R^3 (one position set) or R^6 (two), plus optionally a feature");
  using Point = Eigen::Matrix<double, D, 1>;
  static constexpr int kSets = D >= 6 ? 2 : 1;        // position sets taking part
  static constexpr bool kFeature = D == 4 || D == 7;  // the scalar feature channel

  const Faces* F = nullptr;
  const Vertices* X[2] = {nullptr, nullptr};  // X[1] only for D ≥ 6
  double weight[2] = {1.0, 0.0};
  double sqrt_weight[2] = {1.0, 0.0};
  // The feature channel (kFeature only): per-vertex values h, per-row values s, weight κ.
  const Eigen::VectorXd* h = nullptr;
  const Eigen::VectorXd* s = nullptr;
  double feature_weight = 0.0;
  double sqrt_feature_weight = 0.0;
  double max_feature_squared = 0.0;  // max_j h_j² (the pruned search's rounding allowance)

  JointMesh(const Faces& faces, const Vertices& X0, double w0, const Vertices* X1, double w1)
      : F(&faces) {
    X[0] = &X0;
    X[1] = X1;
    weight[0] = (kSets == 1) ? 1.0 : w0;
    weight[1] = (kSets == 1) ? 0.0 : w1;
    for (int k = 0; k < 2; ++k) sqrt_weight[k] = std::sqrt(weight[k]);
  }

  // The feature channel with weight kappa (relative to the unit weight of X0 when kSets == 1).
  JointMesh& WithFeature(const Eigen::VectorXd* vertex_values, const Eigen::VectorXd* row_values,
                         double kappa) {
    h = vertex_values;
    s = row_values;
    feature_weight = kappa;
    sqrt_feature_weight = std::sqrt(kappa);
    max_feature_squared = h->size() ? h->cwiseAbs2().maxCoeff() : 0.0;
    return *this;
  }

  Point Corner(int face, int k) const {
    const int v = (*F)(face, k);
    Point out;
    out.template head<3>() = sqrt_weight[0] * X[0]->row(v).transpose();
    if constexpr (kSets == 2)
      out.template segment<3>(3) = sqrt_weight[1] * X[1]->row(v).transpose();
    if constexpr (kFeature) out(D - 1) = sqrt_feature_weight * (*h)(v);
    return out;
  }

  // The row point for p_i (and q_i when D ≥ 6); q may be null for D < 6.
  Point Row(const Vertices& p, const Vertices* q, int i) const {
    Point out;
    out.template head<3>() = sqrt_weight[0] * p.row(i).transpose();
    if constexpr (kSets == 2) out.template segment<3>(3) = sqrt_weight[1] * q->row(i).transpose();
    if constexpr (kFeature) out(D - 1) = sqrt_feature_weight * (*s)(i);
    return out;
  }

  SimplexClosestPoint<D> Closest(const Point& row, int face) const {
    return ClosestPointOnTriangle<D>(row, Corner(face, 0), Corner(face, 1), Corner(face, 2));
  }
};

// True when (d2, face) is lexicographically smaller than (best_d2, best_face): the tie rule shared
// by the oracle and the pruned search, so that both pick the same face among exact ties.
inline bool Better(double d2, int face, double best_d2, int best_face) {
  return d2 < best_d2 || (d2 == best_d2 && face < best_face);
}

}  // namespace libmatch::internal
