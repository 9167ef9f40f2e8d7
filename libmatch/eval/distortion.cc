#include "libmatch/eval/distortion.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/ground_truth.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void CheckShapes(const Vertices& X, const Vertices& Y, const Faces& F, const char* what) {
  if (X.rows() != Y.rows())
    throw InputError(std::string(what) + ": " + std::to_string(X.rows()) + " rest vertices but " +
                     std::to_string(Y.rows()) + " mapped vertices");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= X.rows()))
    throw InputError(std::string(what) + ": a face index is outside [0, " +
                     std::to_string(X.rows()) + ")");
}

// First fundamental form [E1 E2]ᵀ[E1 E2] of triangle f on positions P.
Eigen::Matrix2d FundamentalForm(const Vertices& P, const Faces& F, int f) {
  const Eigen::Vector3d e1 = (P.row(F(f, 1)) - P.row(F(f, 0))).transpose();
  const Eigen::Vector3d e2 = (P.row(F(f, 2)) - P.row(F(f, 0))).transpose();
  Eigen::Matrix2d g;
  g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  return g;
}

double TriangleArea(const Vertices& P, const Faces& F, int f) {
  const Eigen::Vector3d e1 = (P.row(F(f, 1)) - P.row(F(f, 0))).transpose();
  const Eigen::Vector3d e2 = (P.row(F(f, 2)) - P.row(F(f, 0))).transpose();
  return 0.5 * e1.cross(e2).norm();
}

}  // namespace

Eigen::VectorXd ConformalDistortion(const Vertices& X, const Vertices& Y, const Faces& F,
                                    double degenerate_ratio) {
  CheckShapes(X, Y, F, "conformal distortion");
  Eigen::VectorXd out(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Matrix2d g_rest = FundamentalForm(X, F, f);
    const Eigen::Matrix2d g = FundamentalForm(Y, F, f);
    const double det_rest = g_rest.determinant();
    const double det = g.determinant();
    // det g = 4 a², so the ratio test on determinants is the squared area ratio.
    if (!(det_rest > 0.0) || !(det > degenerate_ratio * degenerate_ratio * det_rest)) {
      out(f) = kInfinity;
      continue;
    }
    // tr(ĝ⁻¹g) = tr(adj(ĝ) g) / det ĝ.
    Eigen::Matrix2d adj_rest;
    adj_rest << g_rest(1, 1), -g_rest(0, 1), -g_rest(1, 0), g_rest(0, 0);
    const double trace = (adj_rest * g).trace() / det_rest;
    const double sqrt_det = std::sqrt(det / det_rest);
    out(f) = std::max(0.0, trace / sqrt_det - 2.0);
  }
  return out;
}

Eigen::VectorXd AreaDistortion(const Vertices& X, const Vertices& Y, const Faces& F,
                               double source_total_area, double target_total_area,
                               double degenerate_ratio) {
  CheckShapes(X, Y, F, "area distortion");
  if (!(source_total_area > 0.0) || !(target_total_area > 0.0))
    throw InputError("area distortion: total areas must be positive");
  Eigen::VectorXd out(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const double rest = TriangleArea(X, F, f);
    const double mapped = TriangleArea(Y, F, f);
    if (!(rest > 0.0) || !(mapped > degenerate_ratio * rest)) {
      out(f) = kInfinity;
      continue;
    }
    out(f) = std::abs(std::log((mapped / target_total_area) / (rest / source_total_area)));
  }
  return out;
}

Eigen::MatrixX3d MappedTriangleNormals(const TriangleMesh& source, const TriangleMesh& target,
                                       const SurfaceMap& P) {
  if (P.size() != source.num_vertices())
    throw InputError("orientation check: map has " + std::to_string(P.size()) +
                     " rows but the source has " + std::to_string(source.num_vertices()) +
                     " vertices");
  P.Check(target.num_faces(), 1e-6);
  const Faces& F = source.F();
  const Faces& TF = target.F();
  const Eigen::MatrixX3d vertex_normals = VertexNormals(target.V(), TF);
  std::vector<std::vector<int>> faces_of_vertex(target.num_vertices());
  for (int f = 0; f < TF.rows(); ++f)
    for (int k = 0; k < 3; ++k) faces_of_vertex[TF(f, k)].push_back(f);
  // The target faces a mapped point lies on: all faces around it when it sits on a vertex.
  auto faces_of_point = [&](const SurfacePoint& p) {
    const int v = VertexOfSurfacePoint(p, TF, 1e-9);
    return v >= 0 ? faces_of_vertex[v] : std::vector<int>{p.face};
  };
  Eigen::MatrixX3d normals(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    // A target face holding all three mapped corners if there is one (exact for a map that sends
    // the triangle into one face), else the target's smooth vertex-normal field summed over the
    // three mapped corners.
    std::vector<int> common = faces_of_point(P[F(f, 0)]);
    for (int k = 1; k < 3 && !common.empty(); ++k) {
      const std::vector<int> other = faces_of_point(P[F(f, k)]);
      std::vector<int> kept;
      for (int c : common)
        if (std::find(other.begin(), other.end(), c) != other.end()) kept.push_back(c);
      common.swap(kept);
    }
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (!common.empty()) {
      n = target.face_normals().row(common.front()).transpose();
    } else {
      for (int k = 0; k < 3; ++k) {
        const SurfacePoint& p = P[F(f, k)];
        for (int j = 0; j < 3; ++j) n += p.bary(j) * vertex_normals.row(TF(p.face, j)).transpose();
      }
    }
    const double length = n.norm();
    if (length > 0.0) n /= length;
    normals.row(f) = n.transpose();
  }
  return normals;
}

OrientationCheck CheckOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                  const SurfaceMap& P, double degenerate_ratio) {
  OrientationOptions options;
  options.degenerate_ratio = degenerate_ratio;
  return CheckOrientation(source, target, P, options);
}

OrientationCheck CheckOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                  const SurfaceMap& P, const OrientationOptions& options) {
  if (!std::isfinite(options.large_fraction) || options.large_fraction < 0.0)
    throw InputError("orientation check: the large-flip fraction must be finite and >= 0, not " +
                     std::to_string(options.large_fraction));
  const Eigen::MatrixX3d reference = MappedTriangleNormals(source, target, P);
  const Vertices Y = P.Apply(target.V(), target.F());
  const Faces& F = source.F();
  // a_t ≥ fraction · â_t multiplied out (a / A ≥ fraction · â / Â ⇔ a Â ≥ fraction · â A), so a
  // mesh of zero total area gives no NaN.
  const double source_scale = options.common_scale ? target.total_area() : source.total_area();
  const double target_scale = target.total_area();
  OrientationCheck check;
  check.flipped = Eigen::VectorXi::Zero(F.rows());
  check.degenerate = Eigen::VectorXi::Zero(F.rows());
  check.flipped_large = Eigen::VectorXi::Zero(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d e1 = (Y.row(F(f, 1)) - Y.row(F(f, 0))).transpose();
    const Eigen::Vector3d e2 = (Y.row(F(f, 2)) - Y.row(F(f, 0))).transpose();
    const Eigen::Vector3d normal = e1.cross(e2);
    const double mapped_area = 0.5 * normal.norm();
    const double rest_area = source.face_areas()(f);
    if (!(mapped_area > options.degenerate_ratio * rest_area)) {
      check.degenerate(f) = 1;
      ++check.num_degenerate;
      continue;
    }
    if (normal.dot(reference.row(f).transpose()) < 0.0) {
      check.flipped(f) = 1;
      ++check.num_flipped;
      if (mapped_area * source_scale >= options.large_fraction * rest_area * target_scale) {
        check.flipped_large(f) = 1;
        ++check.num_flipped_large;
      }
    }
  }
  return check;
}

}  // namespace libmatch
