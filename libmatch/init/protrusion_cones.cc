#include "libmatch/init/protrusion_cones.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "libmatch/init/landmark_distances.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

int Find(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

std::vector<std::vector<int>> Neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> nbrs(mesh.num_vertices());
  for (int e = 0; e < mesh.num_edges(); ++e) {
    nbrs[mesh.edges()(e, 0)].push_back(mesh.edges()(e, 1));
    nbrs[mesh.edges()(e, 1)].push_back(mesh.edges()(e, 0));
  }
  return nbrs;
}

std::vector<int> LandmarkVertices(const LandmarkPairs& landmarks, bool source) {
  std::vector<int> v;
  for (const auto& [a, b] : landmarks.pairs) v.push_back(source ? a : b);
  return v;
}

struct TipSet {
  std::vector<ProtrusionTip> tips;
  Eigen::MatrixXd descriptors;  // #tips×L, distances to the landmarks / √area
};

// Tips with prominence ≥ min_prominence (at most max_tips), none adjacent to a landmark or to a
// more prominent tip; with `allowed` (#V flags), only tips at allowed vertices.
TipSet FindTips(const TriangleMesh& mesh, const std::vector<int>& landmarks, double min_prominence,
                int max_tips, const std::vector<char>* allowed = nullptr) {
  const Eigen::MatrixXd D = LandmarkEdgeDistances(mesh.V(), mesh.F(), landmarks);
  std::vector<ProtrusionTip> all = ProtrusionTips(mesh, D, min_prominence);
  std::vector<char> taken(mesh.num_vertices(), 0);
  for (int l : landmarks) taken[l] = 1;
  const std::vector<std::vector<int>> nbrs = Neighbours(mesh);
  TipSet out;
  for (const ProtrusionTip& t : all) {
    if (static_cast<int>(out.tips.size()) >= max_tips) break;
    if (allowed && !(*allowed)[t.vertex]) continue;
    bool free = !taken[t.vertex];
    for (int w : nbrs[t.vertex]) free = free && !taken[w];
    if (!free) continue;
    taken[t.vertex] = 1;
    out.tips.push_back(t);
  }
  const double scale = 1.0 / std::sqrt(mesh.total_area());
  out.descriptors.resize(out.tips.size(), D.cols());
  for (size_t k = 0; k < out.tips.size(); ++k)
    out.descriptors.row(k) = scale * D.row(out.tips[k].vertex);
  return out;
}

// Relative difference of the landmark-distance descriptors of source tip i and target tip j.
double Mismatch(const TipSet& s, int i, const TipSet& t, int j) {
  const double size = std::max(s.descriptors.row(i).norm(), t.descriptors.row(j).norm());
  return (s.descriptors.row(i) - t.descriptors.row(j)).norm() / size;
}

std::vector<int> TipVertices(const TipSet& set) {
  std::vector<int> v;
  for (const ProtrusionTip& t : set.tips) v.push_back(t.vertex);
  return v;
}

}  // namespace

std::vector<ProtrusionTip> ProtrusionTips(const TriangleMesh& mesh,
                                          const Eigen::MatrixXd& to_landmarks,
                                          double min_prominence) {
  const int n = mesh.num_vertices();
  const double scale = 1.0 / std::sqrt(mesh.total_area());
  Eigen::VectorXd f(n);
  for (int v = 0; v < n; ++v) f(v) = scale * to_landmarks.row(v).minCoeff();
  const std::vector<std::vector<int>> nbrs = Neighbours(mesh);
  // Superlevel-set persistence: vertices by decreasing f (ties by id), union–find of the regions;
  // each region is named by its highest vertex; when two meet at v the lower one dies there.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return f(a) > f(b) || (f(a) == f(b) && a < b); });
  std::vector<int> parent(n, -1), top(n, -1);
  std::vector<ProtrusionTip> tips;
  for (int v : order) {
    parent[v] = v;
    top[v] = v;
    for (int w : nbrs[v]) {
      if (parent[w] < 0 || !std::isfinite(f(w))) continue;
      int a = Find(parent, v), b = Find(parent, w);
      if (a == b) continue;
      // The region with the lower maximum dies at level f(v).
      if (f(top[a]) < f(top[b]) || (f(top[a]) == f(top[b]) && top[a] > top[b])) std::swap(a, b);
      if (top[b] != v) {  // v itself is not a maximum when it joins an existing region
        const double prominence = f(top[b]) - f(v);
        if (prominence >= min_prominence) tips.push_back({top[b], f(top[b]), prominence});
      }
      parent[b] = a;
    }
  }
  // The global maximum never dies: its prominence is its height.
  if (n > 0 && std::isfinite(f(order[0])) && f(order[0]) >= min_prominence)
    tips.push_back({order[0], f(order[0]), f(order[0])});
  std::sort(tips.begin(), tips.end(), [](const ProtrusionTip& a, const ProtrusionTip& b) {
    return a.prominence > b.prominence || (a.prominence == b.prominence && a.vertex < b.vertex);
  });
  return tips;
}

ProtrusionMatch MatchProtrusionTips(const TriangleMesh& source, const TriangleMesh& target,
                                    const LandmarkPairs& landmarks,
                                    const ProtrusionConeOptions& options) {
  ProtrusionMatch out;
  if (!options.enabled || landmarks.empty()) return out;
  const double half = 0.5 * options.min_prominence;
  const int max_tips = std::clamp(options.max_tips, 0, 12);
  const TipSet s = FindTips(source, LandmarkVertices(landmarks, true), half, max_tips);
  const TipSet t = FindTips(target, LandmarkVertices(landmarks, false), half, max_tips);
  out.source_tips = static_cast<int>(s.tips.size());
  out.target_tips = static_cast<int>(t.tips.size());
  const int ns = out.source_tips, nt = out.target_tips;
  // cost(i, j): relative descriptor difference, or +∞ when the pair is not allowed.
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd cost(ns, nt);
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < nt; ++j) {
      const double c = Mismatch(s, i, t, j);
      const bool prominent =
          std::max(s.tips[i].prominence, t.tips[j].prominence) >= options.min_prominence;
      cost(i, j) = prominent && c < options.max_mismatch ? c : inf;
    }
  // Exact assignment by dynamic programming over the set of used target tips (nt ≤ 12); leaving
  // a source tip unmatched costs max_mismatch, so a pair is made only when it is good enough and
  // the total is least.
  const int full = 1 << nt;
  std::vector<double> best(static_cast<size_t>(ns + 1) * full, inf);
  std::vector<int> choice(static_cast<size_t>(ns + 1) * full, -1);  // −1: source tip unmatched
  best[0] = 0.0;
  for (int i = 0; i < ns; ++i)
    for (int mask = 0; mask < full; ++mask) {
      const double b = best[static_cast<size_t>(i) * full + mask];
      if (b == inf) continue;
      auto relax = [&](int new_mask, double value, int j) {
        const size_t key = static_cast<size_t>(i + 1) * full + new_mask;
        if (value < best[key]) best[key] = value, choice[key] = j;
      };
      relax(mask, b + options.max_mismatch, -1);
      for (int j = 0; j < nt; ++j)
        if (!(mask >> j & 1) && cost(i, j) < inf) relax(mask | 1 << j, b + cost(i, j), j);
    }
  int mask = 0;
  for (int m = 1; m < full; ++m)
    if (best[static_cast<size_t>(ns) * full + m] < best[static_cast<size_t>(ns) * full + mask])
      mask = m;
  std::vector<std::pair<int, int>> chosen;  // (i, j)
  for (int i = ns; i > 0; --i) {
    const int j = choice[static_cast<size_t>(i) * full + mask];
    if (j >= 0) chosen.emplace_back(i - 1, j), mask &= ~(1 << j);
  }
  std::reverse(chosen.begin(), chosen.end());
  for (const auto& [i, j] : chosen) {
    out.pairs.emplace_back(s.tips[i].vertex, t.tips[j].vertex);
    out.mismatch.push_back(cost(i, j));
  }
  return out;
}

ProtrusionMatch MatchGuidedProtrusionTips(const TriangleMesh& source, const TriangleMesh& target,
                                          const LandmarkPairs& landmarks,
                                          const std::function<ProtrusionGuide()>& make_guide,
                                          const ProtrusionConeOptions& options) {
  ProtrusionMatch out;
  if (!options.enabled || landmarks.empty()) return out;
  const double quarter = 0.25 * options.min_prominence;
  const int max_tips = std::clamp(options.max_tips, 0, 12);
  const double scale_s = 1.0 / std::sqrt(source.total_area());
  const double scale_t = 1.0 / std::sqrt(target.total_area());
  std::vector<int> cones_s = LandmarkVertices(landmarks, true);
  std::vector<int> cones_t = LandmarkVertices(landmarks, false);
  ProtrusionGuide guide;
  // The first round's tips: the only candidates of later rounds. rank_s: a source tip's place
  // among them (by prominence); the cones' order shapes HOT's maps.
  std::vector<char> first_s(source.num_vertices(), 0), first_t(target.num_vertices(), 0);
  std::vector<int> rank_s(source.num_vertices(), 0);
  for (int round = 0; static_cast<int>(out.pairs.size()) < max_tips; ++round) {
    const TipSet s = FindTips(source, cones_s, quarter, max_tips, round ? &first_s : nullptr);
    const TipSet t = FindTips(target, cones_t, quarter, max_tips, round ? &first_t : nullptr);
    if (round == 0) {
      out.source_tips = static_cast<int>(s.tips.size());
      out.target_tips = static_cast<int>(t.tips.size());
      for (size_t k = 0; k < s.tips.size(); ++k)
        first_s[s.tips[k].vertex] = 1, rank_s[s.tips[k].vertex] = static_cast<int>(k);
      for (const ProtrusionTip& tip : t.tips) first_t[tip.vertex] = 1;
    }
    if (s.tips.empty() || t.tips.empty()) break;
    if (round == 0) {
      guide = make_guide();
      if (guide.forward.size() != source.num_vertices() ||
          guide.backward.size() != target.num_vertices() || guide.forward.minCoeff() < 0 ||
          guide.forward.maxCoeff() >= target.num_vertices() || guide.backward.minCoeff() < 0 ||
          guide.backward.maxCoeff() >= source.num_vertices())
        throw InputError("protrusion tips: the guide's vertex maps do not fit the meshes");
    }
    // from_t(v, j): edge-path distance from target tip j to target vertex v, √area units.
    const Eigen::MatrixXd from_t =
        scale_t * LandmarkEdgeDistances(target.V(), target.F(), TipVertices(t));
    const Eigen::MatrixXd from_s =
        scale_s * LandmarkEdgeDistances(source.V(), source.F(), TipVertices(s));
    // distance(i, j): the guide distance; a pair needs each to be the other's nearest by it.
    Eigen::MatrixXd distance(s.tips.size(), t.tips.size());
    for (int i = 0; i < distance.rows(); ++i)
      for (int j = 0; j < distance.cols(); ++j)
        distance(i, j) = 0.5 * (from_t(guide.forward(s.tips[i].vertex), j) +
                                from_s(guide.backward(t.tips[j].vertex), i));
    // Mutual nearest pairs, closest first, each at least min_tip_separation from the tip cones
    // already made on both meshes (two peaks of one hand would both become cones otherwise).
    std::vector<std::pair<int, int>> mutual;
    for (int i = 0; i < distance.rows(); ++i) {
      int j = 0, nearest_i = 0;
      distance.row(i).minCoeff(&j);
      distance.col(j).minCoeff(&nearest_i);
      if (nearest_i == i && distance(i, j) < options.max_guide_distance &&
          Mismatch(s, i, t, j) < options.max_mismatch &&
          std::max(s.tips[i].prominence, t.tips[j].prominence) >= options.min_prominence)
        mutual.emplace_back(i, j);
    }
    std::sort(mutual.begin(), mutual.end(), [&](const auto& a, const auto& b) {
      return distance(a.first, a.second) < distance(b.first, b.second);
    });
    int added = 0;
    for (const auto& [i, j] : mutual) {
      bool apart = static_cast<int>(out.pairs.size()) < max_tips;
      for (const auto& [u, w] : out.pairs)
        apart = apart && from_s(u, i) >= options.min_tip_separation &&
                from_t(w, j) >= options.min_tip_separation;
      if (!apart) continue;
      out.pairs.emplace_back(s.tips[i].vertex, t.tips[j].vertex);
      out.mismatch.push_back(Mismatch(s, i, t, j));
      out.guide_distance.push_back(distance(i, j));
      cones_s.push_back(s.tips[i].vertex);
      cones_t.push_back(t.tips[j].vertex);
      ++added;
    }
    if (added == 0) break;
  }
  // In the first round's order of the source tips, as MatchProtrusionTips' pairs.
  std::vector<int> order(out.pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return rank_s[out.pairs[a].first] < rank_s[out.pairs[b].first]; });
  ProtrusionMatch sorted = out;
  for (size_t k = 0; k < order.size(); ++k) {
    sorted.pairs[k] = out.pairs[order[k]];
    sorted.mismatch[k] = out.mismatch[order[k]];
    sorted.guide_distance[k] = out.guide_distance[order[k]];
  }
  return sorted;
}

}  // namespace libmatch
