// Exact closest point of a point to a triangle in R^D (D = 3 for plain projection, D = 6 for the
// paper's joint projection, DESIGN §4). Works from dot products only, so the same code serves every
// dimension, and stays correct for needles, collinear and zero-area triangles.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace libmatch {

// bary: weights of the triangle's corners (a, b, c), b ≥ 0, Σ = 1, so that the closest point is
// bary(0)·a + bary(1)·b + bary(2)·c. squared_distance: |p − that point|², evaluated directly.
template <int D>
struct SimplexClosestPoint {
  Eigen::Vector3d bary;
  double squared_distance;
};

namespace internal {

template <int D>
using PointD = Eigen::Matrix<double, D, 1>;

// |p − (w0·a + w1·b + w2·c)|², computed the way SurfacePoint::Evaluate forms the point, so that a
// result with a unit weight vector lands exactly on the corner.
template <int D>
inline double SquaredDistanceAt(const PointD<D>& p, const PointD<D>& a, const PointD<D>& b,
                                const PointD<D>& c, const Eigen::Vector3d& w) {
  return (p - (w(0) * a + w(1) * b + w(2) * c)).squaredNorm();
}

// Closest point of p on the segment [u, v]: returns the weight s of v (u has 1 − s); s = 0 for a
// segment of zero length.
template <int D>
inline double SegmentParameter(const PointD<D>& p, const PointD<D>& u, const PointD<D>& v) {
  const PointD<D> uv = v - u;
  const double length2 = uv.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp(uv.dot(p - u) / length2, 0.0, 1.0);
}

// Keeps the better of `best` and the candidate weights w (first found wins an exact tie).
template <int D>
inline void KeepBetter(const PointD<D>& p, const PointD<D>& a, const PointD<D>& b,
                       const PointD<D>& c, const Eigen::Vector3d& w, SimplexClosestPoint<D>* best) {
  const double d2 = SquaredDistanceAt<D>(p, a, b, c, w);
  if (d2 < best->squared_distance) *best = {w, d2};
}

}  // namespace internal

// Closest point of p to the triangle (a, b, c) in R^D.
//
// Minimise |a + s·e0 + t·e1 − p|² over s, t ≥ 0, s + t ≤ 1, with e0 = b − a, e1 = c − a. The
// unconstrained minimiser solves the 2×2 Gram system; if it lies in the simplex it is the answer.
// Otherwise the minimum is on an edge whose constraint that minimiser violates (the straight path
// from the constrained to the unconstrained minimum leaves the triangle through an active edge).
// Thin triangles (Gram determinant tiny against |e0|²|e1|²) get every edge and the interior
// candidate compared by their directly evaluated distances, so rounding in the solve cannot hide a
// better point; zero-area triangles reduce to their three edges.
template <int D>
SimplexClosestPoint<D> ClosestPointOnTriangle(const Eigen::Matrix<double, D, 1>& p,
                                              const Eigen::Matrix<double, D, 1>& a,
                                              const Eigen::Matrix<double, D, 1>& b,
                                              const Eigen::Matrix<double, D, 1>& c) {
  using internal::KeepBetter;
  using internal::PointD;
  using internal::SegmentParameter;
  // sin² of the corner angle at a below which the 2×2 solve is not trusted on its own.
  constexpr double kThinTriangle = 1e-8;

  const PointD<D> e0 = b - a, e1 = c - a, r = p - a;
  const double g00 = e0.squaredNorm(), g01 = e0.dot(e1), g11 = e1.squaredNorm();
  const double r0 = e0.dot(r), r1 = e1.dot(r);
  const double det = g00 * g11 - g01 * g01;

  SimplexClosestPoint<D> best{Eigen::Vector3d(1.0, 0.0, 0.0),
                              std::numeric_limits<double>::infinity()};
  bool need_ab = true, need_ac = true, need_bc = true;
  if (det > 0.0) {
    const double s = (g11 * r0 - g01 * r1) / det;  // weight of b
    const double t = (g00 * r1 - g01 * r0) / det;  // weight of c
    const bool thin = !(det > kThinTriangle * g00 * g11);
    if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) {
      KeepBetter<D>(p, a, b, c, Eigen::Vector3d(std::max(0.0, 1.0 - s - t), s, t), &best);
      if (!thin) return best;
    } else if (!thin) {
      need_ab = t < 0.0;
      need_ac = s < 0.0;
      need_bc = s + t > 1.0;
    }
  }
  if (need_ab) {
    const double s = SegmentParameter<D>(p, a, b);
    KeepBetter<D>(p, a, b, c, Eigen::Vector3d(1.0 - s, s, 0.0), &best);
  }
  if (need_ac) {
    const double t = SegmentParameter<D>(p, a, c);
    KeepBetter<D>(p, a, b, c, Eigen::Vector3d(1.0 - t, 0.0, t), &best);
  }
  if (need_bc) {
    const double t = SegmentParameter<D>(p, b, c);
    KeepBetter<D>(p, a, b, c, Eigen::Vector3d(0.0, 1.0 - t, t), &best);
  }
  return best;
}

}  // namespace libmatch
