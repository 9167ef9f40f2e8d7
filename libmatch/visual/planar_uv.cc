#include "libmatch/visual/planar_uv.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixX2d PlanarProjectionUV(const Vertices& V, const PlanarProjection& projection) {
  if (V.rows() == 0) throw InputError("planar projection: the mesh has no vertices");
  if (projection.drop_axis < -1 || projection.drop_axis > 2)
    throw InputError("planar projection: drop_axis must be -1, 0, 1 or 2, not " +
                     std::to_string(projection.drop_axis));
  Eigen::Matrix<double, 3, 2> axes = Eigen::Matrix<double, 3, 2>::Zero();
  if (projection.normal.squaredNorm() > 0.0) {
    const Eigen::Vector3d n = projection.normal.normalized();
    Eigen::Vector3d u = projection.up.cross(n);
    if (u.norm() < 1e-9) u = n.unitOrthogonal();
    axes.col(0) = u.normalized();
    axes.col(1) = n.cross(axes.col(0));
  } else if (projection.drop_axis >= 0) {
    const int a = (projection.drop_axis + 1) % 3, b = (projection.drop_axis + 2) % 3;
    axes(std::min(a, b), 0) = 1.0;
    axes(std::max(a, b), 1) = 1.0;
  } else {
    const Eigen::RowVector3d mean = V.colwise().mean();
    const Eigen::MatrixX3d centred = V.rowwise() - mean;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(centred.transpose() * centred);
    // Eigenvalues ascending: the last two columns span the plane of largest spread.
    axes.col(0) = eigen.eigenvectors().col(2);
    axes.col(1) = eigen.eigenvectors().col(1);
    for (int c = 0; c < 2; ++c) {
      Eigen::Index largest;
      axes.col(c).cwiseAbs().maxCoeff(&largest);
      if (axes(largest, c) < 0.0) axes.col(c) *= -1.0;
    }
  }
  Eigen::MatrixX2d uv = V * axes;
  const Eigen::RowVector2d lo = uv.colwise().minCoeff();
  uv.rowwise() -= lo;
  const double extent = uv.maxCoeff();
  if (extent > 0.0) uv *= projection.repeats / extent;
  return uv;
}

}  // namespace libmatch
