#include "libmatch/mesh/surface_map.h"

#include <cmath>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

SurfaceMap SurfaceMap::FromVertexMap(const Eigen::VectorXi& targets, const Faces& target_faces) {
  // Any face incident to the vertex will do; take the first one found.
  const int nv = target_faces.size() ? target_faces.maxCoeff() + 1 : 0;
  std::vector<int> face_of(nv, -1), corner_of(nv, -1);
  for (int f = target_faces.rows() - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) {
      face_of[target_faces(f, k)] = f;
      corner_of[target_faces(f, k)] = k;
    }
  std::vector<SurfacePoint> points(targets.size());
  for (int i = 0; i < targets.size(); ++i) {
    const int v = targets(i);
    if (v < 0 || v >= nv || face_of[v] < 0)
      throw InputError("vertex map row " + std::to_string(i) + ": target vertex " +
                       std::to_string(v) + " is not a vertex of any target face");
    points[i].face = face_of[v];
    points[i].bary.setZero();
    points[i].bary(corner_of[v]) = 1.0;
  }
  return SurfaceMap(std::move(points));
}

Eigen::MatrixXd SurfaceMap::Apply(const Eigen::MatrixXd& data, const Faces& F) const {
  Eigen::MatrixXd out(size(), data.cols());
  for (int i = 0; i < size(); ++i) out.row(i) = points_[i].Evaluate(data, F);
  return out;
}

Vertices SurfaceMap::Apply(const Vertices& X, const Faces& F) const {
  Vertices out(size(), 3);
  for (int i = 0; i < size(); ++i) out.row(i) = points_[i].Evaluate(X, F);
  return out;
}

Eigen::SparseMatrix<double> SurfaceMap::ToSparse(const Faces& F, int num_target_vertices) const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * points_.size());
  for (int i = 0; i < size(); ++i)
    for (int k = 0; k < 3; ++k) triplets.emplace_back(i, F(points_[i].face, k), points_[i].bary(k));
  Eigen::SparseMatrix<double> P(size(), num_target_vertices);
  P.setFromTriplets(triplets.begin(), triplets.end());  // duplicates (degenerate faces) are summed
  return P;
}

Eigen::VectorXi SurfaceMap::ToVertexMap(const TriangleMesh& target) const {
  Eigen::VectorXi out(size());
  for (int i = 0; i < size(); ++i) {
    const Eigen::RowVector3d p = points_[i].Evaluate(target.V(), target.F());
    int best = target.F()(points_[i].face, 0);
    double best_d = (target.V().row(best) - p).squaredNorm();
    for (int k = 1; k < 3; ++k) {
      const int v = target.F()(points_[i].face, k);
      const double d = (target.V().row(v) - p).squaredNorm();
      if (d < best_d) best = v, best_d = d;
    }
    out(i) = best;
  }
  return out;
}

void SurfaceMap::Check(int num_target_faces, double tolerance) const {
  for (int i = 0; i < size(); ++i) {
    const SurfacePoint& p = points_[i];
    const std::string row = "map row " + std::to_string(i) + ": ";
    if (p.face < 0 || p.face >= num_target_faces)
      throw InputError(row + "face " + std::to_string(p.face) + " is outside [0, " +
                       std::to_string(num_target_faces) + ")");
    if (!p.bary.allFinite()) throw InputError(row + "barycentric coordinates are not finite");
    if (p.bary.minCoeff() < -tolerance)
      throw InputError(row + "negative barycentric coordinate " +
                       std::to_string(p.bary.minCoeff()));
    if (std::abs(p.bary.sum() - 1.0) > tolerance)
      throw InputError(row + "barycentric coordinates sum to " + std::to_string(p.bary.sum()) +
                       ", not 1");
  }
}

}  // namespace libmatch
