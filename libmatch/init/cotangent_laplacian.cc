#include "libmatch/init/cotangent_laplacian.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace libmatch {

Eigen::SparseMatrix<double> CotangentLaplacian(const Vertices& V, const Faces& F,
                                               const CotangentLaplacianOptions& options) {
  const double max_cot = options.max_cotangent;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      // Corner k is opposite the edge (i, j).
      const int c = F(f, k), i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      const Eigen::RowVector3d a = V.row(i) - V.row(c), b = V.row(j) - V.row(c);
      const double cross = a.cross(b).norm();
      const double dot = a.dot(b);
      // cot = cos/sin; a zero-area corner gets the clamp value with the sign of its cosine.
      double cot = cross > 0.0 ? dot / cross : (dot >= 0.0 ? max_cot : -max_cot);
      cot = std::clamp(cot, -max_cot, max_cot);
      const double w = 0.5 * cot;
      triplets.emplace_back(i, j, -w);
      triplets.emplace_back(j, i, -w);
      triplets.emplace_back(i, i, w);
      triplets.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(V.rows(), V.rows());
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

}  // namespace libmatch
