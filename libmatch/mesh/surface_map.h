// SurfacePoint: a point on a triangle mesh (face + barycentric coordinates).
// SurfaceMap: one SurfacePoint per source vertex — the rows of the paper's sparse matrix P
// (source → target) or Q (target → source).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3);  // b ≥ 0, Σb = 1

  // Position of the point on positions X (#Ṽ×k) with faces F.
  template <typename Derived>
  Eigen::Matrix<double, 1, Derived::ColsAtCompileTime> Evaluate(const Eigen::MatrixBase<Derived>& X,
                                                                const Faces& F) const {
    return bary(0) * X.row(F(face, 0)) + bary(1) * X.row(F(face, 1)) + bary(2) * X.row(F(face, 2));
  }
};

class SurfaceMap {
 public:
  SurfaceMap() = default;
  explicit SurfaceMap(std::vector<SurfacePoint> points) : points_(std::move(points)) {}
  // The map that sends source vertex i to target vertex targets(i) (a vertex-to-vertex map).
  static SurfaceMap FromVertexMap(const Eigen::VectorXi& targets, const Faces& target_faces);

  int size() const { return static_cast<int>(points_.size()); }
  const SurfacePoint& operator[](int i) const { return points_[i]; }
  SurfacePoint& operator[](int i) { return points_[i]; }
  const std::vector<SurfacePoint>& points() const { return points_; }

  // P·data: data #Ṽ×k per target vertex → #V×k per source vertex (positions, UVs, normals, ...).
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& data, const Faces& target_faces) const;
  Vertices Apply(const Vertices& X, const Faces& target_faces) const;

  // P as a #V×#Ṽ sparse matrix with three entries per row.
  Eigen::SparseMatrix<double> ToSparse(const Faces& target_faces, int num_target_vertices) const;

  // Vertex-to-vertex map: for each row, the target vertex nearest (Euclidean, on target positions)
  // to the mapped point, among the three corners of its face.
  Eigen::VectorXi ToVertexMap(const TriangleMesh& target) const;

  // Throws InputError unless every row names a face in [0, num_target_faces) and has finite,
  // non-negative barycentrics summing to 1 within `tolerance`.
  void Check(int num_target_faces, double tolerance = 1e-9) const;

 private:
  std::vector<SurfacePoint> points_;
};

}  // namespace libmatch
