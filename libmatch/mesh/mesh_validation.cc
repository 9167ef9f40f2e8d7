#include "libmatch/mesh/mesh_validation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::string Edge(int a, int b) {
  return "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

}  // namespace

bool MeshReport::ok() const {
  return std::none_of(problems.begin(), problems.end(), [](const MeshProblem& p) {
    return p.severity == MeshProblem::Severity::kError;
  });
}

std::string MeshReport::Summary(bool errors_only, int max_items) const {
  std::string out;
  int shown = 0, hidden = 0;
  for (const MeshProblem& p : problems) {
    if (errors_only && p.severity != MeshProblem::Severity::kError) continue;
    if (shown == max_items) {
      ++hidden;
      continue;
    }
    if (!out.empty()) out += "; ";
    out += p.message;
    ++shown;
  }
  if (hidden) out += "; and " + std::to_string(hidden) + " more";
  return out;
}

MeshReport ValidateMesh(const Vertices& V, const Faces& F) {
  MeshReport report;
  auto error = [&](std::string m) {
    report.problems.push_back({MeshProblem::Severity::kError, std::move(m)});
  };
  const int nv = static_cast<int>(V.rows()), nf = static_cast<int>(F.rows());
  if (nv == 0) error("mesh has no vertices");
  if (nf == 0) error("mesh has no faces");
  // Beyond 1e100, squared lengths and areas (and the energies built on them) overflow to infinity.
  constexpr double kMaxCoordinate = 1e100;
  for (int i = 0; i < nv; ++i) {
    if (!V.row(i).allFinite()) {
      error("vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    } else if (V.row(i).cwiseAbs().maxCoeff() > kMaxCoordinate) {
      std::ostringstream m;
      m << "vertex " << i << " has a coordinate of magnitude " << V.row(i).cwiseAbs().maxCoeff()
        << ", beyond 1e100 (squared lengths would overflow); rescale the mesh";
      error(m.str());
    }
  }

  bool indices_ok = true;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv) {
        error("face " + std::to_string(f) + " references vertex " + std::to_string(F(f, k)) +
              " outside [0, " + std::to_string(nv) + ")");
        indices_ok = false;
      }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
      error("face " + std::to_string(f) + " repeats a vertex (" + std::to_string(F(f, 0)) + ", " +
            std::to_string(F(f, 1)) + ", " + std::to_string(F(f, 2)) + ")");
  }
  if (!indices_ok || !report.ok()) return report;  // topology checks need valid, distinct indices

  // Edges: undirected key -> list of (face, directed from->to).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edge_faces;  // (face, from)
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      edge_faces[std::minmax(a, b)].push_back({f, a});
    }
  // Corner union-find for non-manifold vertices: corner id = 3f + k.
  std::vector<int> parent(3 * static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (const auto& [key, faces] : edge_faces) {
    if (faces.size() > 2) {
      std::string list;
      for (const auto& fa : faces) list += (list.empty() ? "" : ", ") + std::to_string(fa.first);
      error("non-manifold edge " + Edge(key.first, key.second) + " is shared by " +
            std::to_string(faces.size()) + " faces (" + list + ")");
      continue;
    }
    if (faces.size() == 2) {
      if (faces[0].second == faces[1].second)
        error("faces " + std::to_string(faces[0].first) + " and " + std::to_string(faces[1].first) +
              " have inconsistent orientation across edge " + Edge(key.first, key.second));
      for (int v : {key.first, key.second}) {
        const int a = Root(parent, corner(faces[0].first, v)),
                  b = Root(parent, corner(faces[1].first, v));
        if (a != b) parent[a] = b;
      }
    }
  }
  std::vector<std::vector<int>> roots(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) roots[F(f, k)].push_back(Root(parent, 3 * f + k));
  for (int v = 0; v < nv; ++v) {
    if (roots[v].empty()) {
      report.unreferenced_vertices.push_back(v);
      continue;
    }
    std::sort(roots[v].begin(), roots[v].end());
    const auto fans = std::unique(roots[v].begin(), roots[v].end()) - roots[v].begin();
    if (fans > 1)
      error("non-manifold vertex " + std::to_string(v) + ": its faces form " +
            std::to_string(fans) + " separate fans");
  }
  if (!report.unreferenced_vertices.empty()) {
    std::string ids;
    for (size_t i = 0; i < std::min<size_t>(5, report.unreferenced_vertices.size()); ++i)
      ids += (i ? ", " : "") + std::to_string(report.unreferenced_vertices[i]);
    if (report.unreferenced_vertices.size() > 5) ids += ", …";
    error(std::to_string(report.unreferenced_vertices.size()) +
          " unreferenced vertices (used by no face: " + ids +
          "); remove them explicitly to proceed");
  }

  // Zero-area faces are refused by every program: the membrane energy divides by the rest area,
  // so on such a face it is undefined (or, just above zero, ~1e12 and stuck), and no repair is
  // faithful to the input. Collapse them in a mesh editor first.
  const double diag2 = (V.colwise().maxCoeff() - V.colwise().minCoeff()).squaredNorm();
  std::string ids;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    if (0.5 * (b - a).cross(c - a).norm() <= 1e-14 * diag2) {
      if (report.zero_area_faces < 5) ids += (ids.empty() ? "" : ", ") + std::to_string(f);
      ++report.zero_area_faces;
    }
  }
  if (report.zero_area_faces)
    error(std::to_string(report.zero_area_faces) + " zero-area faces (" + ids +
          (report.zero_area_faces > 5 ? ", …" : "") +
          "): the elastic energy is undefined on them; collapse them (e.g. in MeshLab) before "
          "matching");
  return report;
}

LoadedMesh LoadMesh(const std::string& path, const LoadOptions& options) {
  ReadOptions read_options;
  read_options.triangulate = options.triangulate;
  MeshData data = ReadMesh(path, read_options);
  MeshReport report = ValidateMesh(data.V, data.F);
  LoadedMesh out;
  out.original_vertex.resize(data.V.rows());
  std::iota(out.original_vertex.begin(), out.original_vertex.end(), 0);

  if (options.remove_unreferenced && !report.unreferenced_vertices.empty()) {
    std::vector<int> new_id(data.V.rows(), -1);
    std::vector<char> used(data.V.rows(), 0);
    for (int f = 0; f < data.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) used[data.F(f, k)] = 1;
    out.original_vertex.clear();
    for (int v = 0; v < data.V.rows(); ++v)
      if (used[v]) {
        new_id[v] = static_cast<int>(out.original_vertex.size());
        out.original_vertex.push_back(v);
      }
    Vertices V(out.original_vertex.size(), 3);
    for (size_t i = 0; i < out.original_vertex.size(); ++i)
      V.row(i) = data.V.row(out.original_vertex[i]);
    for (int f = 0; f < data.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) data.F(f, k) = new_id[data.F(f, k)];
    out.warnings.push_back("removed " + std::to_string(report.unreferenced_vertices.size()) +
                           " unreferenced vertices");
    data.V = std::move(V);
    report = ValidateMesh(data.V, data.F);
  }
  if (!report.ok()) throw InputError(path + ": invalid mesh: " + report.Summary());
  for (const MeshProblem& p : report.problems)
    if (p.severity == MeshProblem::Severity::kWarning) out.warnings.push_back(p.message);
  out.mesh = TriangleMesh(std::move(data.V), std::move(data.F));
  return out;
}

}  // namespace libmatch
