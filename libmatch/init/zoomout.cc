#include "libmatch/init/zoomout.h"

#include <algorithm>
#include <optional>
#include <string>

#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void CheckGuidance(const ZoomOutGuidance& g, Eigen::Index num_A, Eigen::Index num_B) {
  const bool has_features = g.features_A.size() > 0 || g.features_B.size() > 0;
  if (has_features && (g.features_A.rows() != num_A || g.features_B.rows() != num_B ||
                       g.features_A.cols() != g.features_B.cols()))
    throw InputError(
        "ZoomOut: guidance features must be #V_A×m and #V_B×m (got " +
        std::to_string(g.features_A.rows()) + "×" + std::to_string(g.features_A.cols()) + " and " +
        std::to_string(g.features_B.rows()) + "×" + std::to_string(g.features_B.cols()) + ")");
  if (has_features && (!g.features_A.allFinite() || !g.features_B.allFinite()))
    throw InputError("ZoomOut: guidance features must be finite");
  for (size_t k = 0; k < g.pinned.size(); ++k) {
    const auto [a, b] = g.pinned[k];
    if (a < 0 || a >= num_A || b < 0 || b >= num_B)
      throw InputError("ZoomOut: pinned pair " + std::to_string(k) + " (" + std::to_string(a) +
                       ", " + std::to_string(b) + ") is outside [0, " + std::to_string(num_A) +
                       ") × [0, " + std::to_string(num_B) + ")");
  }
}

// [left | right] side by side (right may have no columns).
Eigen::MatrixXd Beside(const Eigen::MatrixXd& left, const Eigen::MatrixXd& right) {
  if (right.cols() == 0) return left;
  Eigen::MatrixXd out(left.rows(), left.cols() + right.cols());
  out << left, right;
  return out;
}

}  // namespace

ZoomOutResult ZoomOut(const Eigen::MatrixXd& C0_AB, const LaplaceSpectrum& A,
                      const LaplaceSpectrum& B, const ZoomOutOptions& options,
                      const std::vector<std::vector<int>>* neighbours_A,
                      const ZoomOutGuidance* guidance) {
  if (!options.exact_nearest &&
      (neighbours_A == nullptr ||
       static_cast<Eigen::Index>(neighbours_A->size()) != A.eigenvectors.rows()))
    throw InputError("ZoomOut: graph-descent conversion needs the vertex neighbours of mesh A");
  const int k0 = static_cast<int>(C0_AB.rows());
  if (C0_AB.cols() != k0) throw InputError("ZoomOut: the initial functional map must be square");
  if (options.step < 1) throw InputError("ZoomOut: step must be at least 1");
  if (options.k_end < k0 || options.k_end > std::min(A.size(), B.size()))
    throw InputError("ZoomOut: k_end = " + std::to_string(options.k_end) + " must lie in [" +
                     std::to_string(k0) + ", " + std::to_string(std::min(A.size(), B.size())) +
                     "] (initial size, eigenpairs available)");
  const ZoomOutGuidance none;
  const ZoomOutGuidance& g = guidance ? *guidance : none;
  CheckGuidance(g, A.eigenvectors.rows(), B.eigenvectors.rows());
  const bool guided = g.features_A.cols() > 0;
  ZoomOutResult result;
  result.C_AB = C0_AB;
  InducedFunctionalMaps induced(A, B);
  std::optional<GraphDescent> descent;  // checks the neighbour lists once, not every iteration
  if (!options.exact_nearest) descent.emplace(*neighbours_A);
  int k = k0;
  while (true) {
    result.embedded_A.noalias() = A.eigenvectors.leftCols(k) * result.C_AB.transpose();
    Eigen::MatrixXd guided_points;
    if (guided) guided_points = Beside(result.embedded_A, g.features_A);
    const Eigen::MatrixXd& points = guided ? guided_points : result.embedded_A;
    const Eigen::MatrixXd queries = Beside(B.eigenvectors.leftCols(k), g.features_B);
    if (options.exact_nearest || k == k0)
      result.map_BA = NearestRowIndices(points, queries);
    else
      result.map_BA = descent->Query(points, queries, result.map_BA);
    for (const auto& [a, b] : g.pinned) result.map_BA(b) = a;
    if (k == options.k_end) break;
    k = std::min(options.k_end, k + options.step);
    result.C_AB = induced.Update(result.map_BA, k);
  }
  return result;
}

}  // namespace libmatch
