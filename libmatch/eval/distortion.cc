#include "libmatch/eval/distortion.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/eval/mapped_orientation.h"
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

// The map runs from every source vertex onto the target's faces.
void CheckMap(const TriangleMesh& source, const TriangleMesh& target, const SurfaceMap& P) {
  if (P.size() != source.num_vertices())
    throw InputError("orientation check: map has " + std::to_string(P.size()) +
                     " rows but the source has " + std::to_string(source.num_vertices()) +
                     " vertices");
  P.Check(target.num_faces(), 1e-6);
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
  CheckMap(source, target, P);
  const MappedTriangleOrientation orientation(source, target);
  Eigen::MatrixX3d normals(source.num_faces(), 3);
  for (int f = 0; f < source.num_faces(); ++f)
    normals.row(f) = orientation.ReferenceNormal(f, P).transpose();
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
  CheckMap(source, target, P);
  const MappedTriangleOrientation orientation(source, target, options.degenerate_ratio);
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
    double mapped_area = 0.0;
    const MappedTriangleOrientation::State state = orientation.Of(f, P, Y, &mapped_area);
    if (state == MappedTriangleOrientation::kDegenerate) {
      check.degenerate(f) = 1;
      ++check.num_degenerate;
    } else if (state == MappedTriangleOrientation::kFlipped) {
      check.flipped(f) = 1;
      ++check.num_flipped;
      const double rest_area = source.face_areas()(f);
      if (mapped_area * source_scale >= options.large_fraction * rest_area * target_scale) {
        check.flipped_large(f) = 1;
        ++check.num_flipped_large;
      }
    }
  }
  return check;
}

}  // namespace libmatch
