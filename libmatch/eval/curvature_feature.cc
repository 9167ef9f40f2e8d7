#include "libmatch/eval/curvature_feature.h"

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

}  // namespace libmatch
