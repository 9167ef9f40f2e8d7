#include "libmatch/driver/fold_guard.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "libmatch/eval/distortion.h"

namespace libmatch {
namespace {

// s_f = ⟨(y1 − y0) × (y2 − y0), ñ_f⟩.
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
  // Protected triangles and the signed area each must stay above: s_f > 2 â_f · margin.
  std::vector<int> guarded;
  std::vector<double> floor;
  for (int f = 0; f < num_faces; ++f) {
    const double min_area = 2.0 * rest_areas(f) * options.margin;
    if (SignedArea(before, F, normals, f) > min_area) {
      guarded.push_back(f);
      floor.push_back(min_area);
    }
  }
  const Vertices step = *after - before;
  std::vector<int> halvings(before.rows(), 0);
  std::vector<char> shorten(before.rows(), 0);
  for (;;) {
    bool failing = false;
    for (size_t k = 0; k < guarded.size(); ++k) {
      const int f = guarded[k];
      if (SignedArea(*after, F, normals, f) > floor[k]) continue;
      failing = true;
      for (int c = 0; c < 3; ++c) shorten[F(f, c)] = 1;  // (those that move, below)
    }
    if (!failing) break;
    ++report.rounds;
    for (int v = 0; v < static_cast<int>(before.rows()); ++v) {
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
