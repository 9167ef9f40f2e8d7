#include "libmatch/eval/distortion.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void CheckShapes(const Vertices& X, const Vertices& Y, const Faces& F, const char* what) {
  if (X.rows() != Y.rows())
    throw InputError(std::string(what) + ": " + std::to_string(X.rows()) + " rest vertices but " +
                     std::to_string(Y.rows()) + " mapped vertices");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= X.rows()))
    throw InputError(std::string(what) + ": a face index is outside [0, " + std::to_string(X.rows()) + ")");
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

OrientationCheck CheckOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                  const SurfaceMap& P, double degenerate_ratio) {
  if (P.size() != source.num_vertices())
    throw InputError("orientation check: map has " + std::to_string(P.size()) + " rows but the source has " +
                     std::to_string(source.num_vertices()) + " vertices");
  P.Check(target.num_faces(), 1e-6);
  const Vertices Y = P.Apply(target.V(), target.F());
  const Faces& F = source.F();
  OrientationCheck check;
  check.flipped = Eigen::VectorXi::Zero(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d e1 = (Y.row(F(f, 1)) - Y.row(F(f, 0))).transpose();
    const Eigen::Vector3d e2 = (Y.row(F(f, 2)) - Y.row(F(f, 0))).transpose();
    const Eigen::Vector3d normal = e1.cross(e2);
    if (!(0.5 * normal.norm() > degenerate_ratio * source.face_areas()(f))) {
      ++check.num_degenerate;
      continue;
    }
    Eigen::Vector3d surface_normal = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) surface_normal += target.face_normals().row(P[F(f, k)].face).transpose();
    if (normal.dot(surface_normal) < 0.0) {
      check.flipped(f) = 1;
      ++check.num_flipped;
    }
  }
  return check;
}

}  // namespace libmatch
