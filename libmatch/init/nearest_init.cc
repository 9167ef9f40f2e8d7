#include "libmatch/init/nearest_init.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <limits>
#include <vector>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Closest point to q on triangle (a, b, c) in 3-D: barycentric weights.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, r = q - a;
  const double g11 = e1.squaredNorm(), g12 = e1.dot(e2), g22 = e2.squaredNorm();
  const double h1 = e1.dot(r), h2 = e2.dot(r), det = g11 * g22 - g12 * g12;
  if (det > 1e-14 * g11 * g22 && det > 0.0) {
    const double s = (g22 * h1 - g12 * h2) / det, t = (g11 * h2 - g12 * h1) / det;
    if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) return Eigen::Vector3d(1.0 - s - t, s, t);
  }
  const Eigen::Vector3d* p[3] = {&a, &b, &c};
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d w(1, 0, 0);
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const Eigen::Vector3d d = *p[j] - *p[i];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - *p[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist2 = (*p[i] + u * d - q).squaredNorm();
    if (dist2 < best) best = dist2, w.setZero(), w(i) = 1.0 - u, w(j) = u;
  }
  return w;
}

}  // namespace

SurfaceMap ClosestSurfacePoints(const Vertices& points, const Vertices& V, const Faces& F) {
  // Exact by a ball test: the nearest vertex at distance d bounds the answer, and any face with a
  // point within d of q has all its corners within d + (its longest edge) of q.
  if (F.rows() == 0) throw InputError("closest points: the mesh has no faces");
  std::vector<std::vector<int>> faces_of(V.rows());
  double longest = 0.0;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      faces_of[F(f, k)].push_back(f);
      longest = std::max(longest, (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm());
    }
  const Eigen::MatrixXd Vd = V;
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd, 3>;
  const Tree tree(3, std::cref(Vd), 16);
  std::vector<SurfacePoint> out(points.rows());
  std::vector<std::pair<Eigen::Index, double>> ball;
  std::vector<int> candidates;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d q = points.row(i).transpose();
    Eigen::Index nearest = 0;
    double d2 = 0.0;
    tree.query(q.data(), 1, &nearest, &d2);
    const double radius = std::sqrt(d2) + longest;
    ball.clear();
    tree.index->radiusSearch(q.data(), radius * radius, ball, nanoflann::SearchParams());
    candidates.clear();
    for (const auto& [v, dist2] : ball)
      candidates.insert(candidates.end(), faces_of[v].begin(), faces_of[v].end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    double best = std::numeric_limits<double>::infinity();
    for (int f : candidates) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      const Eigen::Vector3d w = ClosestOnTriangle(q, a, b, c);
      const double dist2 = (w(0) * a + w(1) * b + w(2) * c - q).squaredNorm();
      if (dist2 < best) best = dist2, out[i].face = f, out[i].bary = w;
    }
  }
  return SurfaceMap(std::move(out));
}

NearestInitResult NearestInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                     const LandmarkPairs& landmarks,
                                     const NearestInitOptions& options) {
  if (source.num_faces() == 0 || target.num_faces() == 0)
    throw InputError("nearest init: a mesh has no faces");
  const bool uses_landmarks = options.alignment == RigidAlignmentMethod::kLandmarks ||
                              options.alignment == RigidAlignmentMethod::kLandmarksThenIcp;
  if (uses_landmarks) CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  Similarity to_unit_s, to_unit_t;  // identity unless normalising
  if (options.normalize_area) {
    to_unit_s = UnitAreaSimilarity(source);
    to_unit_t = UnitAreaSimilarity(target);
  }
  const TriangleMesh S = source.WithVertices(to_unit_s.Apply(source.V()));
  const TriangleMesh T = target.WithVertices(to_unit_t.Apply(target.V()));
  NearestInitResult result;
  switch (options.alignment) {
    case RigidAlignmentMethod::kNone:
      break;
    case RigidAlignmentMethod::kLandmarks:
      result.alignment = AlignByLandmarks(S.V(), T.V(), landmarks, options.icp.allow_reflection);
      break;
    case RigidAlignmentMethod::kIcp:
      result.alignment = AlignIcp(S, T, options.icp, &result.icp);
      break;
    case RigidAlignmentMethod::kLandmarksThenIcp:
      result.alignment = RefineIcp(
          S, T, AlignByLandmarks(S.V(), T.V(), landmarks, options.icp.allow_reflection), options.icp);
      break;
  }
  const Vertices aligned_source = result.alignment.Apply(S.V());
  result.maps.forward = ClosestSurfacePoints(aligned_source, T.V(), T.F());
  result.maps.backward = ClosestSurfacePoints(T.V(), aligned_source, S.F());
  return result;
}

}  // namespace libmatch
