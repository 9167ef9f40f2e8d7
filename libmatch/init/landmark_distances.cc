#include "libmatch/init/landmark_distances.h"

#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "libmatch/init/nearest_rows.h"
#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixXd LandmarkEdgeDistances(const Vertices& V, const Faces& F,
                                      const std::vector<int>& landmarks) {
  const int n = static_cast<int>(V.rows());
  for (int l : landmarks)
    if (l < 0 || l >= n)
      throw InputError("landmark distances: landmark vertex " + std::to_string(l) +
                       " outside [0, " + std::to_string(n) + ")");
  const std::vector<std::vector<int>> neighbours = VertexNeighbours(F, n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n, static_cast<Eigen::Index>(landmarks.size()), kInf);
  using Entry = std::pair<double, int>;  // (tentative distance, vertex)
  for (size_t l = 0; l < landmarks.size(); ++l) {
    auto dist = D.col(static_cast<Eigen::Index>(l));
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    dist(landmarks[l]) = 0.0;
    queue.emplace(0.0, landmarks[l]);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist(v)) continue;  // stale entry
      for (int w : neighbours[v]) {
        const double through_v = d + (V.row(v) - V.row(w)).norm();
        if (through_v < dist(w)) {
          dist(w) = through_v;
          queue.emplace(through_v, w);
        }
      }
    }
  }
  return D;
}

}  // namespace libmatch
