#include "libmatch/multiscale/mesh_hierarchy.h"

#include <string>
#include <unordered_map>

#include "libmatch/multiscale/edge_collapse.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

MeshLevel SimplifyLevel(const TriangleMesh& fine, int target_vertices, const std::vector<int>& keep,
                        int threads, CollapseCost cost) {
  CollapsedMesh collapsed = CollapseEdges(fine.V(), fine.F(), target_vertices, keep, cost);
  MeshLevel level;
  level.mesh = TriangleMesh(std::move(collapsed.V), std::move(collapsed.F));
  level.finer_vertex = collapsed.input_vertex;
  level.full_vertex = collapsed.input_vertex;
  level.finer_on_this = ProjectOnce(fine.V(), level.mesh.V(), level.mesh.F(), threads);
  return level;
}

MeshHierarchy::MeshHierarchy(const TriangleMesh& full, const std::vector<int>& vertex_counts,
                             const std::vector<int>& keep, int threads, CollapseCost cost)
    : full_(&full) {
  for (size_t l = 0; l < vertex_counts.size(); ++l) {
    if (vertex_counts[l] < 4 || vertex_counts[l] >= full.num_vertices() ||
        (l > 0 && vertex_counts[l] <= vertex_counts[l - 1]))
      throw InputError("multiscale.levels: vertex counts must increase, each in [4, " +
                       std::to_string(full.num_vertices()) +
                       ") (the full mesh is always the last level)");
  }
  // Finest coarse level first, each simplified from the one above it.
  coarse_.resize(vertex_counts.size());
  std::vector<int> keep_here = keep;
  for (int l = static_cast<int>(vertex_counts.size()) - 1; l >= 0; --l) {
    const bool below_full = l + 1 < static_cast<int>(vertex_counts.size());
    coarse_[l] = SimplifyLevel(below_full ? coarse_[l + 1].mesh : full, vertex_counts[l], keep_here,
                               threads, cost);
    if (below_full)
      for (int i = 0; i < coarse_[l].full_vertex.size(); ++i)
        coarse_[l].full_vertex(i) = coarse_[l + 1].full_vertex(coarse_[l].finer_vertex(i));
    keep_here = LevelVertices(l, keep);
  }
}

const TriangleMesh& MeshHierarchy::mesh(int level) const {
  return level == num_levels() - 1 ? *full_ : coarse_.at(level).mesh;
}

std::vector<int> MeshHierarchy::LevelVertices(int level, const std::vector<int>& full_ids) const {
  if (level == num_levels() - 1) return full_ids;
  std::unordered_map<int, int> at_level;
  const Eigen::VectorXi& ids = coarse_.at(level).full_vertex;
  for (int i = 0; i < ids.size(); ++i) at_level[ids(i)] = i;
  std::vector<int> out;
  for (int id : full_ids) {
    const auto it = at_level.find(id);
    if (it == at_level.end())
      throw InputError("multiscale: vertex " + std::to_string(id) + " did not survive to level " +
                       std::to_string(level));
    out.push_back(it->second);
  }
  return out;
}

}  // namespace libmatch
