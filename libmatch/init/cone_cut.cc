#include "libmatch/init/cone_cut.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Shortest edge path from `from` to `to` avoiding `blocked` vertices (Dijkstra on edge lengths).
std::vector<int> ShortestPath(const TriangleMesh& mesh, const std::vector<std::vector<int>>& nbrs,
                              int from, int to, const std::vector<char>& blocked,
                              const std::string& what) {
  const int n = mesh.num_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from] = 0.0;
  queue.emplace(0.0, from);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (v == to) break;
    for (int w : nbrs[v]) {
      if (blocked[w] && w != to) continue;
      const double nd = d + (mesh.V().row(v) - mesh.V().row(w)).norm();
      if (nd < dist[w]) dist[w] = nd, prev[w] = v, queue.emplace(nd, w);
    }
  }
  if (prev[to] < 0 && to != from)
    throw InputError(what + ": no cut path between cone vertices " + std::to_string(from) +
                     " and " + std::to_string(to));
  std::vector<int> path;
  for (int v = to; v != -1; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

void CheckClosedGenusZero(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.num_components() != 1 || !mesh.boundary_loops().empty() || mesh.genus() != 0)
    throw InputError(what + ": needs a closed, connected genus-0 mesh (this one has " +
                     std::to_string(mesh.num_components()) + " component(s), genus " +
                     std::to_string(mesh.genus()) + ", " +
                     std::to_string(mesh.boundary_loops().size()) + " boundary loop(s))");
}

void CheckCones(const TriangleMesh& mesh, const std::vector<int>& cones, bool forbid_adjacent,
                const std::string& what) {
  const int n = mesh.num_vertices();
  std::vector<int> cone_index(n, -1);
  for (size_t k = 0; k < cones.size(); ++k) {
    if (cones[k] < 0 || cones[k] >= n)
      throw InputError(what + ": cone " + std::to_string(k) + " (vertex " +
                       std::to_string(cones[k]) + ") is outside the mesh");
    if (cone_index[cones[k]] >= 0)
      throw InputError(what + ": cones " + std::to_string(cone_index[cones[k]]) + " and " +
                       std::to_string(k) + " are the same vertex " + std::to_string(cones[k]) +
                       "; the cones must be distinct");
    cone_index[cones[k]] = static_cast<int>(k);
  }
  if (!forbid_adjacent) return;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int a = cone_index[mesh.edges()(e, 0)], b = cone_index[mesh.edges()(e, 1)];
    if (a >= 0 && b >= 0)
      throw InputError(what + ": cones " + std::to_string(std::min(a, b)) + " and " +
                       std::to_string(std::max(a, b)) + " (vertices " +
                       std::to_string(cones[std::min(a, b)]) + ", " +
                       std::to_string(cones[std::max(a, b)]) +
                       ") are adjacent; cones must be at least two edges apart");
  }
}

ConeCut CutThroughCones(const TriangleMesh& mesh, const std::vector<int>& cones,
                        const std::string& what) {
  const int n = mesh.num_vertices();
  const int m = static_cast<int>(cones.size());
  const Faces& F = mesh.F();
  std::vector<std::vector<int>> nbrs(n);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    nbrs[mesh.edges()(e, 0)].push_back(mesh.edges()(e, 1));
    nbrs[mesh.edges()(e, 1)].push_back(mesh.edges()(e, 0));
  }
  ConeCut cut;
  cut.path = {cones[0]};
  cut.cone_path_index = {0};
  std::vector<char> blocked(n, 0);
  for (int s = 0; s + 1 < m; ++s) {
    std::fill(blocked.begin(), blocked.end(), 0);
    for (int v : cut.path) blocked[v] = 1;
    for (int l = s + 2; l < m; ++l) blocked[cones[l]] = 1;
    const std::vector<int> leg =
        ShortestPath(mesh, nbrs, cut.path.back(), cones[s + 1], blocked, what);
    cut.path.insert(cut.path.end(), leg.begin() + 1, leg.end());
    cut.cone_path_index.push_back(static_cast<int>(cut.path.size()) - 1);
  }

  // Directed edge (v, a) → face with v followed by a (counter-clockwise).
  std::map<std::pair<int, int>, int> face_of_edge;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) face_of_edge[{F(f, k), F(f, (k + 1) % 3)}] = f;
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == v) return k;
    return -1;
  };
  cut.cut_faces = F;
  cut.copy_of.assign(n, -1);
  cut.segment_of.assign(n, -1);
  cut.original.resize(n);
  for (int v = 0; v < n; ++v) cut.original[v] = v;
  std::vector<char> is_cone(n, 0);
  for (int c : cones) is_cone[c] = 1;
  const int path_length = static_cast<int>(cut.path.size());
  for (int idx = 1; idx + 1 < path_length; ++idx) {
    const int v = cut.path[idx], p = cut.path[idx - 1], nx = cut.path[idx + 1];
    cut.copy_of[v] = static_cast<int>(cut.original.size());
    cut.original.push_back(v);
    if (!is_cone[v])
      for (int s = 0; s + 1 < m; ++s)
        if (idx > cut.cone_path_index[s] && idx < cut.cone_path_index[s + 1]) cut.segment_of[v] = s;
    // Faces around v counter-clockwise from edge (v, next) up to edge (v, prev) lie left of the
    // path p → v → next and keep v; the fan from (v, prev) round to (v, next) lies right and
    // gets the copy. (A closed manifold has a complete fan around every vertex.)
    auto start = face_of_edge.find({v, p});
    if (start == face_of_edge.end()) throw InputError(what + ": cut path edge without a face");
    int f = start->second;
    for (int guard = 0; guard <= static_cast<int>(F.rows()); ++guard) {
      const int k = corner(f, v);
      const int a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      if (a == nx) break;
      cut.cut_faces(f, k) = cut.copy_of[v];
      const auto next = face_of_edge.find({v, b});
      if (next == face_of_edge.end()) throw InputError(what + ": open one-ring at a path vertex");
      f = next->second;
    }
  }
  return cut;
}

}  // namespace libmatch
