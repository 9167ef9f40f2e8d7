// Generated mesh pairs with known ground truth for the initial-map tests: the same smooth shape
// sampled by two independent triangulations (different generator resolutions, the source also
// rotated on its parameter domain), the target deformed slightly and moved rigidly.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "libmatch/eval/euclidean_error.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch::testing {

struct MatchingPair {
  TriangleMesh source, target;
  Vertices truth_forward;           // #V_s×3: true image of each source vertex, on the target
  Vertices truth_forward_mirrored;  // the image under the shape's left/right symmetry
  Vertices truth_backward;          // #V_t×3: true image of each target vertex, on the source
  LandmarkPairs landmarks;
  Eigen::Matrix3d R;  // target = R·(deformed shape) + t
  Eigen::RowVector3d t;
};

inline Eigen::Matrix3d TestRotation() {
  return Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
}

// The ellipsoid with semi-axes 1.5, 1, 0.7 on an icosphere with `subdiv` subdivisions. x ↦ −x is
// an isometry of it, so a map that swaps the two halves is as good as the true one for every
// intrinsic quantity.
inline TriangleMesh Ellipsoid(int subdiv) {
  const TriangleMesh sphere = MakeIcosphere(subdiv);
  Vertices V = sphere.V();
  V.col(0) *= 1.5;
  V.col(2) *= 0.7;
  return TriangleMesh(V, sphere.F());
}

namespace detail {
inline int NearestRow(const Vertices& V, const Eigen::RowVector3d& p) {
  int best = 0;
  (V.rowwise() - p).rowwise().squaredNorm().minCoeff(&best);
  return best;
}
}  // namespace detail

// Ellipsoid (semi-axes 1.5, 1, 0.7, symmetric under x ↦ −x among others): source from a rotated
// icosphere with `source_subdiv` subdivisions, target from an icosphere with `target_subdiv`, with
// an extra mild non-isometric bend and a rigid motion. Landmarks at `num_landmarks` generic points.
// With `bumps`, four Gaussian bumps (placed symmetrically under x ↦ −x) make a shape whose low
// eigenfunctions no longer embed it, so a small functional map is visibly coarse.
// `bump_height` and `bump_width` (squared-distance scale) shape them, `target_bump_height` (when
// positive) makes the target's differ: e.g. 2.5, 0.02 and 3.2 make four long thin arms, none
// carrying a landmark, longer on the target (a non-isometric pair).
inline MatchingPair MakeEllipsoidPair(int source_subdiv = 3, int target_subdiv = 4,
                                      int num_landmarks = 4, bool bumps = false,
                                      double bump_height = 0.6, double bump_width = 0.1,
                                      double target_bump_height = -1.0) {
  const auto shape_with = [=](const Eigen::RowVector3d& p, double height) {
    double radius = 1.0;
    if (bumps) {
      const Eigen::RowVector3d centres[] = {
          {0.8, 0.6, 0.0}, {-0.8, 0.6, 0.0}, {0.5, -0.5, 0.7}, {-0.5, -0.5, 0.7}};
      for (const auto& c : centres)
        radius += height * std::exp(-(p - c.normalized()).squaredNorm() / bump_width);
    }
    return Eigen::RowVector3d(1.5 * radius * p.x(), radius * p.y(), 0.7 * radius * p.z());
  };
  const auto shape = [&](const Eigen::RowVector3d& p) { return shape_with(p, bump_height); };
  const auto bent = [&](const Eigen::RowVector3d& p) {
    Eigen::RowVector3d q = shape_with(p, target_bump_height > 0 ? target_bump_height : bump_height);
    q.z() += 0.08 * p.x() * p.y();
    return q;
  };
  const Eigen::Matrix3d spin =
      Eigen::AngleAxisd(0.37, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const TriangleMesh sphere_s = MakeIcosphere(source_subdiv);
  const TriangleMesh sphere_t = MakeIcosphere(target_subdiv);
  const Vertices dir_s = sphere_s.V() * spin.transpose();  // unit directions of source vertices
  const Vertices& dir_t = sphere_t.V();
  MatchingPair pair;
  pair.R = TestRotation();
  pair.t = Eigen::RowVector3d(0.4, -1.2, 2.0);
  auto move = [&](const Eigen::RowVector3d& p) -> Eigen::RowVector3d {
    return p * pair.R.transpose() + pair.t;
  };
  Vertices Vs(dir_s.rows(), 3), Vt(dir_t.rows(), 3);
  pair.truth_forward.resize(dir_s.rows(), 3);
  pair.truth_forward_mirrored.resize(dir_s.rows(), 3);
  for (int i = 0; i < dir_s.rows(); ++i) {
    const Eigen::RowVector3d d = dir_s.row(i);
    Vs.row(i) = shape(d);
    pair.truth_forward.row(i) = move(bent(d));
    pair.truth_forward_mirrored.row(i) = move(bent(Eigen::RowVector3d(-d.x(), d.y(), d.z())));
  }
  pair.truth_backward.resize(dir_t.rows(), 3);
  for (int j = 0; j < dir_t.rows(); ++j) {
    Vt.row(j) = move(bent(dir_t.row(j)));
    pair.truth_backward.row(j) = shape(dir_t.row(j));
  }
  pair.source = TriangleMesh(Vs, sphere_s.F());
  pair.target = TriangleMesh(Vt, sphere_t.F());
  const Eigen::RowVector3d generic[] = {{0.6, 0.5, 0.62},   {-0.3, 0.8, -0.5}, {0.1, -0.7, 0.7},
                                        {-0.8, -0.3, -0.5}, {0.7, -0.6, -0.2}, {-0.5, 0.2, 0.8}};
  for (int l = 0; l < num_landmarks && l < 6; ++l) {
    const int s = detail::NearestRow(dir_s, generic[l].normalized());
    const int t = detail::NearestRow(dir_t, dir_s.row(s));
    pair.landmarks.pairs.emplace_back(s, t);
  }
  return pair;
}

// Torus (R = 1, r = 0.4, stretched along x): source n_s×m_s, target n_t×m_t grid resolution.
inline MatchingPair MakeTorusPair(int n_s = 36, int m_s = 14, int n_t = 50, int m_t = 18) {
  const double R0 = 1.0, r0 = 0.4;
  const auto surface = [&](double u, double w) {
    return Eigen::RowVector3d(1.3 * (R0 + r0 * std::cos(w)) * std::cos(u),
                              (R0 + r0 * std::cos(w)) * std::sin(u), r0 * std::sin(w));
  };
  const auto angles = [&](const Eigen::RowVector3d& p, double* u, double* w) {
    *u = std::atan2(p.y(), p.x());
    *w = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R0);
  };
  const TriangleMesh torus_s = MakeTorus(n_s, m_s, R0, r0);
  const TriangleMesh torus_t = MakeTorus(n_t, m_t, R0, r0);
  MatchingPair pair;
  pair.R = TestRotation();
  pair.t = Eigen::RowVector3d(-0.7, 0.3, 1.1);
  auto move = [&](const Eigen::RowVector3d& p) -> Eigen::RowVector3d {
    return p * pair.R.transpose() + pair.t;
  };
  const double du = 0.5 * 2 * M_PI / n_s;  // shift the source samples by half a row
  Vertices Vs(torus_s.num_vertices(), 3), Vt(torus_t.num_vertices(), 3);
  pair.truth_forward.resize(Vs.rows(), 3);
  pair.truth_forward_mirrored.resize(Vs.rows(), 3);
  for (int i = 0; i < Vs.rows(); ++i) {
    double u, w;
    angles(torus_s.V().row(i), &u, &w);
    u += du;
    Vs.row(i) = surface(u, w);
    pair.truth_forward.row(i) = move(surface(u, w));
    pair.truth_forward_mirrored.row(i) = move(surface(-u, w));  // mirror y ↦ −y
  }
  pair.truth_backward.resize(Vt.rows(), 3);
  for (int j = 0; j < Vt.rows(); ++j) {
    double u, w;
    angles(torus_t.V().row(j), &u, &w);
    Vt.row(j) = move(surface(u, w));
    pair.truth_backward.row(j) = surface(u, w);
  }
  pair.source = TriangleMesh(Vs, torus_s.F());
  pair.target = TriangleMesh(Vt, torus_t.F());
  const double lm[][2] = {{0.3, 0.2}, {2.1, 2.5}, {4.0, -1.3}, {-0.9, 1.0}};
  for (const auto& a : lm) {
    const Eigen::RowVector3d ps = surface(a[0], a[1]), pt = move(surface(a[0], a[1]));
    pair.landmarks.pairs.emplace_back(detail::NearestRow(Vs, ps), detail::NearestRow(Vt, pt));
  }
  return pair;
}

}  // namespace libmatch::testing
