#include "libmatch/mesh/submesh.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <utility>

#include "libmatch/mesh/edge_path_distances.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

bool ShareEdge(const Faces& F, int f, int g) {
  int shared = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) shared += F(f, a) == F(g, b);
  return shared >= 2;
}

// At every vertex, keeps only the largest fan of kept faces. Returns whether a face was dropped.
bool DropSmallerFans(const Faces& F, const std::vector<std::vector<int>>& vertex_faces,
                     std::vector<char>* keep) {
  bool changed = false;
  for (const std::vector<int>& around : vertex_faces) {
    std::vector<int> kept;
    for (int f : around)
      if ((*keep)[f]) kept.push_back(f);
    if (kept.size() < 2) continue;
    std::vector<int> parent(kept.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t i = 0; i < kept.size(); ++i)
      for (size_t j = i + 1; j < kept.size(); ++j)
        if (ShareEdge(F, kept[i], kept[j])) parent[Find(parent, i)] = Find(parent, j);
    std::vector<int> size(kept.size(), 0);
    for (size_t i = 0; i < kept.size(); ++i) ++size[Find(parent, i)];
    const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    for (size_t i = 0; i < kept.size(); ++i)
      if (Find(parent, i) != largest) (*keep)[kept[i]] = 0, changed = true;
  }
  return changed;
}

// Keeps only the largest edge-connected group of kept faces. Returns whether a face was dropped.
bool KeepLargestComponent(const TriangleMesh& mesh, std::vector<char>* keep) {
  const int nf = mesh.num_faces();
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Hinge& h : mesh.hinges())
    if ((*keep)[h.face0] && (*keep)[h.face1]) parent[Find(parent, h.face0)] = Find(parent, h.face1);
  std::vector<int> size(nf, 0);
  for (int f = 0; f < nf; ++f)
    if ((*keep)[f]) ++size[Find(parent, f)];
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  bool changed = false;
  for (int f = 0; f < nf; ++f)
    if ((*keep)[f] && Find(parent, f) != largest) (*keep)[f] = 0, changed = true;
  return changed;
}

}  // namespace

Submesh ExtractSubmesh(const TriangleMesh& mesh, const std::vector<char>& keep_face) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices();
  if (static_cast<int>(keep_face.size()) != nf)
    throw InputError("ExtractSubmesh: keep_face has " + std::to_string(keep_face.size()) +
                     " entries for " + std::to_string(nf) + " faces");
  std::vector<char> keep(keep_face.size());
  for (int f = 0; f < nf; ++f) keep[f] = keep_face[f] != 0;
  if (std::find(keep.begin(), keep.end(), 1) == keep.end())
    throw InputError("ExtractSubmesh: no face selected");
  const Faces& F = mesh.F();
  std::vector<std::vector<int>> vertex_faces(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) vertex_faces[F(f, k)].push_back(f);
  // Dropping a fan can split another vertex's fan or the component, so repeat until stable.
  while (DropSmallerFans(F, vertex_faces, &keep) | KeepLargestComponent(mesh, &keep)) {
  }

  Submesh part;
  std::vector<int> new_index(nv, -1);
  for (int f = 0; f < nf; ++f) {
    if (!keep[f]) continue;
    part.original_face.push_back(f);
    for (int k = 0; k < 3; ++k)
      if (new_index[F(f, k)] < 0) {
        new_index[F(f, k)] = static_cast<int>(part.original_vertex.size());
        part.original_vertex.push_back(F(f, k));
      }
  }
  Vertices V(part.original_vertex.size(), 3);
  for (size_t i = 0; i < part.original_vertex.size(); ++i)
    V.row(i) = mesh.V().row(part.original_vertex[i]);
  Faces Fp(part.original_face.size(), 3);
  for (size_t i = 0; i < part.original_face.size(); ++i)
    for (int k = 0; k < 3; ++k) Fp(i, k) = new_index[F(part.original_face[i], k)];
  part.mesh = TriangleMesh(std::move(V), std::move(Fp));
  return part;
}

std::vector<char> FacesWithinRadius(const TriangleMesh& mesh, int center, double radius) {
  const Eigen::VectorXd distance = EdgePathDistances(mesh.V(), mesh.F(), {center}).col(0);
  std::vector<char> keep(mesh.num_faces(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    keep[f] = distance[mesh.F()(f, 0)] <= radius && distance[mesh.F()(f, 1)] <= radius &&
              distance[mesh.F()(f, 2)] <= radius;
  return keep;
}

SurfaceMap RestrictMap(const SurfaceMap& map, const Submesh& part) {
  std::vector<SurfacePoint> rows;
  rows.reserve(part.original_vertex.size());
  for (int v : part.original_vertex) {
    if (v < 0 || v >= map.size())
      throw InputError("RestrictMap: the map has " + std::to_string(map.size()) +
                       " rows, the part needs row " + std::to_string(v));
    rows.push_back(map[v]);
  }
  return SurfaceMap(std::move(rows));
}

}  // namespace libmatch
