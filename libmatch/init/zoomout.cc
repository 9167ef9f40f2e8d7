#include "libmatch/init/zoomout.h"

#include <algorithm>
#include <string>

#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/util/error.h"

namespace libmatch {

ZoomOutResult ZoomOut(const Eigen::MatrixXd& C0_AB, const LaplaceSpectrum& A,
                      const LaplaceSpectrum& B, const ZoomOutOptions& options,
                      const std::vector<std::vector<int>>* neighbours_A) {
  if (!options.exact_nearest &&
      (neighbours_A == nullptr || static_cast<Eigen::Index>(neighbours_A->size()) != A.eigenvectors.rows()))
    throw InputError("ZoomOut: graph-descent conversion needs the vertex neighbours of mesh A");
  const int k0 = static_cast<int>(C0_AB.rows());
  if (C0_AB.cols() != k0) throw InputError("ZoomOut: the initial functional map must be square");
  if (options.step < 1) throw InputError("ZoomOut: step must be at least 1");
  if (options.k_end < k0 || options.k_end > std::min(A.size(), B.size()))
    throw InputError("ZoomOut: k_end = " + std::to_string(options.k_end) + " must lie in [" +
                     std::to_string(k0) + ", " + std::to_string(std::min(A.size(), B.size())) +
                     "] (initial size, eigenpairs available)");
  ZoomOutResult result;
  result.C_AB = C0_AB;
  int k = k0;
  while (true) {
    if (options.exact_nearest || k == k0) {
      result.map_BA = VertexMapFromFunctionalMap(result.C_AB, A.eigenvectors.leftCols(k),
                                                 B.eigenvectors.leftCols(k));
    } else {
      result.map_BA = NearestRowsByGraphDescent(A.eigenvectors.leftCols(k) * result.C_AB.transpose(),
                                                B.eigenvectors.leftCols(k), *neighbours_A,
                                                result.map_BA);
    }
    if (k == options.k_end) break;
    k = std::min(options.k_end, k + options.step);
    result.C_AB = FunctionalMapFromVertexMap(result.map_BA, A, B, k, k);
  }
  return result;
}

}  // namespace libmatch
