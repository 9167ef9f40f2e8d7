#include "libmatch/init/functional_map_conversion.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "libmatch/init/nearest_rows.h"
#include "libmatch/mesh/vertex_ids.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using RowRef = Eigen::Ref<const Eigen::RowVectorXd>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr char kVertexMapOfA[] = "functional map from vertex map: vertex map T_BA (ids of mesh A)";

void CheckShapes(const Eigen::MatrixXd& C_AB, const Eigen::MatrixXd& Phi_A,
                 const Eigen::MatrixXd& Phi_B) {
  if (C_AB.rows() != Phi_B.cols() || C_AB.cols() != Phi_A.cols())
    throw InputError("functional map conversion: C is " + std::to_string(C_AB.rows()) + "x" +
                     std::to_string(C_AB.cols()) + " but the bases have " +
                     std::to_string(Phi_B.cols()) + " and " + std::to_string(Phi_A.cols()) +
                     " columns");
}

// Every corner of F_A (#F_A×3) a vertex of a mesh with num_vertices vertices.
void CheckFaces(const Faces& F_A, Eigen::Index num_vertices, const std::string& what) {
  for (int f = 0; f < F_A.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F_A(f, k) < 0 || F_A(f, k) >= num_vertices)
        throw InputError(what + ": face " + std::to_string(f) + " of A has vertex " +
                         std::to_string(F_A(f, k)) + ", outside [0, " +
                         std::to_string(num_vertices) + ")");
}

// k_A, k_B in [0, size of each spectrum].
void CheckBasisSizes(int k_A, int k_B, const LaplaceSpectrum& A, const LaplaceSpectrum& B,
                     const std::string& what) {
  if (k_A < 0 || k_A > A.size() || k_B < 0 || k_B > B.size())
    throw InputError(what + ": basis sizes k_A = " + std::to_string(k_A) + ", k_B = " +
                     std::to_string(k_B) + " must lie in [0, " + std::to_string(A.size()) +
                     "] and [0, " + std::to_string(B.size()) + "] (eigenpairs available)");
}

}  // namespace

Eigen::VectorXi VertexMapFromFunctionalMap(const Eigen::MatrixXd& C_AB,
                                           const Eigen::MatrixXd& Phi_A,
                                           const Eigen::MatrixXd& Phi_B) {
  CheckShapes(C_AB, Phi_A, Phi_B);
  return NearestRowIndices(Phi_A * C_AB.transpose(), Phi_B);
}

Eigen::Vector3d ClosestPointOnTriangleBarycentric(const RowRef& q, const RowRef& a, const RowRef& b,
                                                  const RowRef& c) {
  // Minimise |a + s·e1 + t·e2 − q|² over the simplex s, t ≥ 0, s + t ≤ 1: a convex QP whose
  // minimiser is the free minimiser if feasible, else the best of the three edge minimisers.
  // The differences stay unevaluated expressions: no heap temporaries, and the same values (each
  // reduction starts at element 0 whether its operands are stored or computed on the fly).
  const auto e1 = b - a;
  const auto e2 = c - a;
  const auto r = q - a;
  const double g11 = e1.squaredNorm(), g12 = e1.dot(e2), g22 = e2.squaredNorm();
  const double h1 = e1.dot(r), h2 = e2.dot(r);
  const double det = g11 * g22 - g12 * g12;
  if (det > 1e-14 * g11 * g22 && det > 0.0) {
    const double s = (g22 * h1 - g12 * h2) / det, t = (g11 * h2 - g12 * h1) / det;
    if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) return Eigen::Vector3d(1.0 - s - t, s, t);
  }
  // Edges: segment p0 + u·(p1 − p0), u ∈ [0, 1].
  const RowRef* corners[3] = {&a, &b, &c};
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_w(1.0, 0.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const RowRef& p0 = *corners[i];
    const auto d = *corners[j] - p0;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - p0).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist2 = (p0 + u * d - q).squaredNorm();
    if (dist2 < best) {
      best = dist2;
      best_w.setZero();
      best_w(i) = 1.0 - u;
      best_w(j) = u;
    }
  }
  return best_w;
}

SurfaceMap SurfaceMapFromFunctionalMap(const Eigen::MatrixXd& C_AB, const Eigen::MatrixXd& Phi_A,
                                       const Eigen::MatrixXd& Phi_B, const Faces& F_A) {
  return RefineVertexMapToSurfacePoints(C_AB, Phi_A, Phi_B, F_A,
                                        VertexMapFromFunctionalMap(C_AB, Phi_A, Phi_B));
}

SurfaceMap RefineVertexMapToSurfacePoints(const Eigen::MatrixXd& C_AB, const Eigen::MatrixXd& Phi_A,
                                          const Eigen::MatrixXd& Phi_B, const Faces& F_A,
                                          const Eigen::VectorXi& T_BA) {
  CheckShapes(C_AB, Phi_A, Phi_B);
  return RefineVertexMapToSurfacePoints(Eigen::MatrixXd(Phi_A * C_AB.transpose()), Phi_B, F_A,
                                        T_BA);
}

SurfaceMap RefineVertexMapToSurfacePoints(const Eigen::MatrixXd& embedded_A,
                                          const Eigen::MatrixXd& Phi_B, const Faces& F_A,
                                          const Eigen::VectorXi& T_BA) {
  if (embedded_A.cols() != Phi_B.cols())
    throw InputError("surface point refinement: the embedding has " +
                     std::to_string(embedded_A.cols()) + " columns, the basis of B " +
                     std::to_string(Phi_B.cols()));
  if (T_BA.size() != Phi_B.rows())
    throw InputError("surface point refinement: vertex map has " + std::to_string(T_BA.size()) +
                     " rows for " + std::to_string(Phi_B.rows()) + " vertices");
  CheckVertexIds(T_BA, embedded_A.rows(), "surface point refinement: vertex map (ids of mesh A)");
  CheckFaces(F_A, embedded_A.rows(), "surface point refinement");
  std::vector<std::vector<int>> faces_of(embedded_A.rows());
  for (int f = 0; f < F_A.rows(); ++f)
    for (int k = 0; k < 3; ++k) faces_of[F_A(f, k)].push_back(f);
  // Row-major copies: every corner and query is one contiguous row, read without temporaries.
  const RowMatrix E = embedded_A, Q = Phi_B;
  std::vector<SurfacePoint> points(Q.rows());
  for (Eigen::Index y = 0; y < Q.rows(); ++y) {
    const int x = T_BA(y);
    if (faces_of[x].empty())
      throw InputError("surface point refinement: vertex map entry " + std::to_string(y) +
                       " is vertex " + std::to_string(x) + ", which is not a vertex of any face");
    const auto q = Q.row(y);
    double best = std::numeric_limits<double>::infinity();
    for (int f : faces_of[x]) {
      const auto a = E.row(F_A(f, 0)), b = E.row(F_A(f, 1)), c = E.row(F_A(f, 2));
      const Eigen::Vector3d w = ClosestPointOnTriangleBarycentric(q, a, b, c);
      const double dist2 = (w(0) * a + w(1) * b + w(2) * c - q).squaredNorm();
      if (dist2 < best) {
        best = dist2;
        points[y].face = f;
        points[y].bary = w;
      }
    }
  }
  return SurfaceMap(std::move(points));
}

Eigen::MatrixXd FunctionalMapFromVertexMap(const Eigen::VectorXi& T_BA, const LaplaceSpectrum& A,
                                           const LaplaceSpectrum& B, int k_A, int k_B) {
  if (T_BA.size() != B.eigenvectors.rows())
    throw InputError("functional map from vertex map: map has " + std::to_string(T_BA.size()) +
                     " rows, mesh has " + std::to_string(B.eigenvectors.rows()) + " vertices");
  CheckBasisSizes(k_A, k_B, A, B, "functional map from vertex map");
  CheckVertexIds(T_BA, A.eigenvectors.rows(), kVertexMapOfA);
  Eigen::MatrixXd pulled(T_BA.size(), k_A);
  for (Eigen::Index y = 0; y < T_BA.size(); ++y)
    pulled.row(y) = A.eigenvectors.row(T_BA(y)).head(k_A);
  return B.eigenvectors.leftCols(k_B).transpose() * B.mass.asDiagonal() * pulled;
}

const Eigen::MatrixXd& InducedFunctionalMaps::Update(const Eigen::VectorXi& T_BA, int k) {
  const Eigen::Index k_old = C_.rows();
  if (T_BA_.size() == 0 || k < k_old || T_BA.size() != T_BA_.size()) {
    C_ = FunctionalMapFromVertexMap(T_BA, A_, B_, k, k);
    T_BA_ = T_BA;
    return C_;
  }
  CheckBasisSizes(k, k, A_, B_, "functional map from vertex map");
  const Eigen::MatrixXd& Phi_A = A_.eigenvectors;
  const Eigen::MatrixXd& Phi_B = B_.eigenvectors;
  const Eigen::VectorXd& mass = B_.mass;
  const Eigen::Index n = T_BA.size();
  CheckVertexIds(T_BA, Phi_A.rows(), kVertexMapOfA);
  std::vector<Eigen::Index> changed;
  for (Eigen::Index y = 0; y < n; ++y)
    if (T_BA(y) != T_BA_(y)) changed.push_back(y);
  // Old block: C += Σ_changed y  m_y Φ_B(y)ᵀ (Φ_A(T(y)) − Φ_A(T_old(y))), as one product.
  const Eigen::Index c = static_cast<Eigen::Index>(changed.size());
  Eigen::MatrixXd weighted_B(c, k_old), difference_A(c, k_old);
  for (Eigen::Index i = 0; i < c; ++i) {
    const Eigen::Index y = changed[i];
    weighted_B.row(i) = mass(y) * Phi_B.row(y).head(k_old);
    difference_A.row(i) = Phi_A.row(T_BA(y)).head(k_old) - Phi_A.row(T_BA_(y)).head(k_old);
  }
  Eigen::MatrixXd C(k, k);
  C.topLeftCorner(k_old, k_old) = C_;
  C.topLeftCorner(k_old, k_old).noalias() += weighted_B.transpose() * difference_A;
  // New columns (old rows) and new rows (all columns): direct products with the pulled-back basis.
  if (k > k_old) {
    Eigen::MatrixXd pulled(n, k);  // Φ_A[T_BA, :k], gathered column by column (contiguous reads)
    for (Eigen::Index j = 0; j < k; ++j)
      for (Eigen::Index y = 0; y < n; ++y) pulled(y, j) = Phi_A(T_BA(y), j);
    // Column by column: matrix-vector products (a matrix product with 1–2 columns is slower).
    for (Eigen::Index j = k_old; j < k; ++j) {
      const Eigen::VectorXd mass_pulled = mass.cwiseProduct(pulled.col(j));
      C.col(j).head(k_old).noalias() = Phi_B.leftCols(k_old).transpose() * mass_pulled;
      const Eigen::VectorXd mass_B = mass.cwiseProduct(Phi_B.col(j));
      C.row(j).noalias() = (pulled.transpose() * mass_B).transpose();
    }
  }
  C_ = std::move(C);
  T_BA_ = T_BA;
  return C_;
}

Eigen::MatrixXd FunctionalMapFromSurfaceMap(const SurfaceMap& map_BA, const Faces& F_A,
                                            const LaplaceSpectrum& A, const LaplaceSpectrum& B,
                                            int k_A, int k_B) {
  if (map_BA.size() != B.eigenvectors.rows())
    throw InputError("functional map from surface map: map has " + std::to_string(map_BA.size()) +
                     " rows, mesh has " + std::to_string(B.eigenvectors.rows()) + " vertices");
  CheckBasisSizes(k_A, k_B, A, B, "functional map from surface map");
  map_BA.Check(static_cast<int>(F_A.rows()), 1e-6);
  CheckFaces(F_A, A.eigenvectors.rows(), "functional map from surface map");
  const Eigen::MatrixXd pulled = map_BA.Apply(A.eigenvectors.leftCols(k_A).eval(), F_A);
  return B.eigenvectors.leftCols(k_B).transpose() * B.mass.asDiagonal() * pulled;
}

}  // namespace libmatch
