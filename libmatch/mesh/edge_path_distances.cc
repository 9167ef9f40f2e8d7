#include "libmatch/mesh/edge_path_distances.h"

#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixXd EdgePathDistances(const Vertices& V, const Faces& F,
                                  const std::vector<int>& sources) {
  const int n = static_cast<int>(V.rows());
  for (int s : sources)
    if (s < 0 || s >= n)
      throw InputError("edge-path distances: vertex " + std::to_string(s) + " outside [0, " +
                       std::to_string(n) + ")");
  // Each face lists its three edges; an interior edge appears twice, which Dijkstra does not mind.
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < 0 || a >= n || b < 0 || b >= n)
        throw InputError("edge-path distances: face " + std::to_string(f) +
                         " references a vertex outside [0, " + std::to_string(n) + ")");
      const double length = (V.row(a) - V.row(b)).norm();
      adjacent[a].emplace_back(b, length);
      adjacent[b].emplace_back(a, length);
    }
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n, static_cast<Eigen::Index>(sources.size()),
                                                std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;  // (tentative distance, vertex)
  for (size_t s = 0; s < sources.size(); ++s) {
    auto distance = D.col(static_cast<Eigen::Index>(s));
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    distance(sources[s]) = 0.0;
    queue.emplace(0.0, sources[s]);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance(v)) continue;  // stale entry
      for (const auto& [w, length] : adjacent[v])
        if (d + length < distance(w)) queue.emplace(distance(w) = d + length, w);
    }
  }
  return D;
}

}  // namespace libmatch
