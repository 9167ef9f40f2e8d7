#include "libmatch/eval/curvature_feature.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace libmatch {

Eigen::VectorXd CurvatureFeature(const TriangleMesh& mesh, CurvatureEstimator estimator,
                                 double quantile, int smoothing) {
  Eigen::VectorXd H = MeanCurvature(mesh, estimator);
  if (quantile < 1.0 && H.size() > 0) {
    std::vector<double> magnitude(H.size());
    for (int i = 0; i < H.size(); ++i) magnitude[i] = std::abs(H(i));
    const size_t k = std::min(magnitude.size() - 1,
                              static_cast<size_t>(std::floor(quantile * (magnitude.size() - 1))));
    std::nth_element(magnitude.begin(), magnitude.begin() + k, magnitude.end());
    const double limit = magnitude[k];
    H = H.cwiseMax(-limit).cwiseMin(limit);
  }
  const Eigen::MatrixX2i& E = mesh.edges();
  for (int round = 0; round < smoothing; ++round) {
    Eigen::VectorXd sum = H, count = Eigen::VectorXd::Ones(H.size());
    for (int e = 0; e < E.rows(); ++e) {
      sum(E(e, 0)) += H(E(e, 1));
      sum(E(e, 1)) += H(E(e, 0));
      count(E(e, 0)) += 1;
      count(E(e, 1)) += 1;
    }
    H = sum.cwiseQuotient(count);
  }
  return H;
}

Eigen::MatrixX3d FeatureGradients(const TriangleMesh& mesh, const Eigen::VectorXd& values) {
  const Vertices& V = mesh.V();
  const Faces& F = mesh.F();
  Eigen::MatrixX3d G = Eigen::MatrixX3d::Zero(F.rows(), 3);
  for (int t = 0; t < F.rows(); ++t) {
    const double area = mesh.face_areas()(t);
    if (!(area > 0.0)) continue;
    const Eigen::Vector3d n = mesh.face_normals().row(t).transpose();
    const Eigen::Vector3d x0 = V.row(F(t, 0)).transpose(), x1 = V.row(F(t, 1)).transpose(),
                          x2 = V.row(F(t, 2)).transpose();
    const double v0 = values(F(t, 0));
    const Eigen::Vector3d g =
        ((values(F(t, 1)) - v0) * n.cross(x0 - x2) + (values(F(t, 2)) - v0) * n.cross(x1 - x0)) /
        (2.0 * area);
    G.row(t) = g.transpose();
  }
  return G;
}

}  // namespace libmatch
