#include "libmatch/driver/fold_repair.h"

#include <algorithm>
#include <vector>

#include "libmatch/eval/distortion.h"
#include "libmatch/projection/projector.h"

namespace libmatch {
namespace {

int Bad(const OrientationCheck& c) { return c.num_flipped + c.num_degenerate; }

// Corners of the flipped or degenerate mapped triangles, grown by `rings` rings.
std::vector<int> FreeVertices(const Faces& F, const std::vector<std::vector<int>>& neighbours,
                              const OrientationCheck& check, int rings) {
  std::vector<char> is_free(neighbours.size(), 0);
  for (int f = 0; f < F.rows(); ++f)
    if (check.flipped(f) || check.degenerate(f))
      for (int k = 0; k < 3; ++k) is_free[F(f, k)] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> grown = is_free;
    for (size_t v = 0; v < neighbours.size(); ++v)
      if (is_free[v])
        for (int w : neighbours[v]) grown[w] = 1;
    is_free.swap(grown);
  }
  std::vector<int> ids;
  for (size_t v = 0; v < is_free.size(); ++v)
    if (is_free[v] && !neighbours[v].empty()) ids.push_back(static_cast<int>(v));
  return ids;
}

// Connected components of the free vertices `ids` along source edges: #V entries, the region of
// each free vertex (0, 1, …) and -1 elsewhere.
std::vector<int> Regions(const std::vector<int>& ids,
                         const std::vector<std::vector<int>>& neighbours) {
  std::vector<int> region(neighbours.size(), -2);
  for (int v : ids) region[v] = -1;  // free, not yet labelled
  int next = 0;
  std::vector<int> stack;
  for (int seed : ids) {
    if (region[seed] != -1) continue;
    region[seed] = next;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : neighbours[v])
        if (region[w] == -1) {
          region[w] = next;
          stack.push_back(w);
        }
    }
    ++next;
  }
  for (int& r : region) r = std::max(r, -1);
  return region;
}

}  // namespace

SurfaceMap RepairFolds(const TriangleMesh& source, const TriangleMesh& target, const SurfaceMap& P,
                       const FoldRepairOptions& options, FoldRepairStats* stats) {
  std::vector<std::vector<int>> neighbours(source.num_vertices());
  for (int e = 0; e < source.num_edges(); ++e) {
    neighbours[source.edges()(e, 0)].push_back(source.edges()(e, 1));
    neighbours[source.edges()(e, 1)].push_back(source.edges()(e, 0));
  }
  SurfaceMap current = P;
  OrientationCheck check = CheckOrientation(source, target, current);
  FoldRepairStats s;
  s.flipped_before = check.num_flipped;
  s.degenerate_before = check.num_degenerate;

  const Projector projector(target.F(), target.V());
  int rings = 1;
  for (int round = 0; round < options.max_rounds && Bad(check) > 0; ++round) {
    const std::vector<int> ids = FreeVertices(source.F(), neighbours, check, rings);
    Vertices images = current.Apply(target.V(), target.F());  // #V×3, the free rows relaxed
    SurfaceMap candidate = current;
    Vertices averages(static_cast<int>(ids.size()), 3);
    // Averaging spreads over about one ring per sweep: more sweeps for a larger disc.
    for (int sweep = 0; sweep < options.sweeps * rings; ++sweep) {
      for (size_t k = 0; k < ids.size(); ++k) {
        Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
        for (int w : neighbours[ids[k]]) sum += images.row(w);
        averages.row(static_cast<int>(k)) = sum / static_cast<double>(neighbours[ids[k]].size());
      }
      const SurfaceMap projected =
          projector.Project(averages, nullptr, 1.0, 0.0, nullptr, options.threads);
      for (size_t k = 0; k < ids.size(); ++k) {
        candidate[ids[k]] = projected[static_cast<int>(k)];
        images.row(ids[k]) = projected[static_cast<int>(k)].Evaluate(target.V(), target.F());
      }
    }
    // Keep the relaxed rows of each connected free region that folds less than before; a
    // triangle touches at most one region, so the regions are judged independently.
    const OrientationCheck next = CheckOrientation(source, target, candidate);
    const std::vector<int> region = Regions(ids, neighbours);
    const int num_regions =
        region.empty() ? 0 : *std::max_element(region.begin(), region.end()) + 1;
    std::vector<int> bad_before(num_regions, 0), bad_after(num_regions, 0);
    std::vector<int> flipped_before(num_regions, 0), flipped_after(num_regions, 0);
    for (int f = 0; f < source.num_faces(); ++f) {
      int r = -1;
      for (int k = 0; k < 3 && r < 0; ++k) r = region[source.F()(f, k)];
      if (r < 0) continue;
      bad_before[r] += check.flipped(f) + check.degenerate(f);
      bad_after[r] += next.flipped(f) + next.degenerate(f);
      flipped_before[r] += check.flipped(f);
      flipped_after[r] += next.flipped(f);
    }
    bool all_kept = true, any_kept = false;
    for (int v : ids) {
      const int r = region[v];
      if (bad_after[r] < bad_before[r] && flipped_after[r] <= flipped_before[r]) {
        current[v] = candidate[v];
        any_kept = true;
      } else {
        all_kept = false;
      }
    }
    if (any_kept) {
      check = CheckOrientation(source, target, current);
      ++s.rounds_accepted;
    }
    if (!all_kept) ++rings;  // some regions' borders fold too: relax larger discs next round
  }
  s.flipped_after = check.num_flipped;
  s.degenerate_after = check.num_degenerate;
  for (int i = 0; i < P.size(); ++i)
    if (current[i].face != P[i].face || current[i].bary != P[i].bary) ++s.rows_changed;
  if (stats) *stats = s;
  return current;
}

}  // namespace libmatch
