#include "libmatch/driver/fold_guard.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "libmatch/eval/distortion.h"

namespace libmatch {
namespace {

// ⟨(y1 − y0) × (y2 − y0), ñ_f⟩ = 2 â_f s_f.
double SignedArea(const Vertices& Y, const Faces& F, const Eigen::MatrixX3d& normals, int f) {
  const Eigen::Vector3d y0 = Y.row(F(f, 0)).transpose();
  const Eigen::Vector3d e1 = Y.row(F(f, 1)).transpose() - y0;
  const Eigen::Vector3d e2 = Y.row(F(f, 2)).transpose() - y0;
  return e1.cross(e2).dot(normals.row(f).transpose());
}

}  // namespace

FoldGuardReport GuardFolds(const Faces& F, const Eigen::VectorXd& rest_areas,
                           const Eigen::MatrixX3d& normals, const Vertices& before, Vertices* after,
                           const FoldGuardOptions& options) {
  FoldGuardReport report;
  const int num_faces = static_cast<int>(F.rows());
  const int num_vertices = static_cast<int>(before.rows());
  Eigen::VectorXd s_before(num_faces);
  std::vector<char> on_fold(num_vertices, 0);  // a corner of a triangle with s_f ≤ 0
  for (int f = 0; f < num_faces; ++f) {
    s_before(f) = SignedArea(before, F, normals, f);
    if (!(s_before(f) > 0.0))
      for (int c = 0; c < 3; ++c) on_fold[F(f, c)] = 1;
  }
  // Protected triangles and the (doubled) signed area each must keep.
  std::vector<int> guarded;
  std::vector<double> floor;
  for (int f = 0; f < num_faces; ++f) {
    if (on_fold[F(f, 0)] || on_fold[F(f, 1)] || on_fold[F(f, 2)]) continue;
    guarded.push_back(f);
    floor.push_back(std::min(2.0 * rest_areas(f) * options.margin, s_before(f)));
  }
  const Vertices step = *after - before;
  std::vector<int> halvings(num_vertices, 0);
  std::vector<char> shorten(num_vertices, 0);
  for (;;) {
    bool failing = false;
    for (size_t k = 0; k < guarded.size(); ++k) {
      const int f = guarded[k];
      const double s = SignedArea(*after, F, normals, f);
      if (s > 0.0 && s >= floor[k]) continue;
      failing = true;
      for (int c = 0; c < 3; ++c) shorten[F(f, c)] = 1;
    }
    if (!failing) break;
    ++report.rounds;
    for (int v = 0; v < num_vertices; ++v) {
      if (!shorten[v]) continue;
      shorten[v] = 0;
      // Not moving, or already reverted: a failing triangle has another corner that moves.
      if (halvings[v] > options.max_halvings || step.row(v).isZero(0.0)) continue;
      ++halvings[v];
      if (halvings[v] > options.max_halvings)
        after->row(v) = before.row(v);
      else
        after->row(v) = before.row(v) + std::ldexp(1.0, -halvings[v]) * step.row(v);
    }
  }
  for (int h : halvings) {
    report.vertices_held_back += h > 0;
    report.vertices_reverted += h > options.max_halvings;
  }
  return report;
}

Eigen::MatrixX3d FoldReferenceNormals(const TriangleMesh& rest, const TriangleMesh& other,
                                      const SurfaceMap& map) {
  Eigen::MatrixX3d normals = MappedTriangleNormals(rest, other, map);
  if (2 * CheckOrientation(rest, other, map).num_flipped > rest.num_faces()) normals = -normals;
  return normals;
}

}  // namespace libmatch
