#include "libmatch/mesh/triangle_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

struct HalfEdge {
  int lo, hi;  // undirected key
  int from, to, opposite, face;
};

int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

TriangleMesh::TriangleMesh(Vertices V, Faces F) : V_(std::move(V)), F_(std::move(F)) {
  for (int f = 0; f < F_.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) < 0 || F_(f, k) >= V_.rows())
        throw InputError("face " + std::to_string(f) + " references vertex " +
                         std::to_string(F_(f, k)) + " outside [0, " + std::to_string(V_.rows()) +
                         ")");
  ComputeTopology();
  ComputeGeometry();
}

TriangleMesh TriangleMesh::WithVertices(const Vertices& Vnew) const {
  TriangleMesh m(*this);
  m.V_ = Vnew;
  m.ComputeGeometry();
  return m;
}

void TriangleMesh::ComputeTopology() {
  const int nf = num_faces();
  std::vector<HalfEdge> half(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F_(f, k), b = F_(f, (k + 1) % 3), c = F_(f, (k + 2) % 3);
      half[3 * f + k] = {std::min(a, b), std::max(a, b), a, b, c, f};
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.face < y.face);
  });

  std::vector<Eigen::Vector2i> edges, boundary;
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    const size_t count = j - i;
    edges.emplace_back(half[i].lo, half[i].hi);
    if (count == 1) {
      boundary.emplace_back(half[i].from, half[i].to);
    } else if (count == 2 && half[i].from == half[i + 1].to) {
      const HalfEdge& h0 = half[i];
      const HalfEdge& h1 = half[i + 1];
      hinges_.push_back({h0.from, h0.to, h0.opposite, h1.opposite, h0.face, h1.face});
    } else if (count == 2) {
      throw InputError("faces " + std::to_string(half[i].face) + " and " +
                       std::to_string(half[i + 1].face) +
                       " are inconsistently oriented across edge (" + std::to_string(half[i].lo) +
                       ", " + std::to_string(half[i].hi) + ")");
    } else {
      throw InputError("non-manifold edge (" + std::to_string(half[i].lo) + ", " +
                       std::to_string(half[i].hi) + ") is shared by " + std::to_string(count) +
                       " faces");
    }
    i = j;
  }
  edges_.resize(static_cast<int>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) edges_.row(e) = edges[e].transpose();
  boundary_edges_.resize(static_cast<int>(boundary.size()), 2);
  for (size_t e = 0; e < boundary.size(); ++e) boundary_edges_.row(e) = boundary[e].transpose();

  // Boundary loops: follow boundary half-edges from -> to.
  std::unordered_multimap<int, int> next_edge;
  for (int e = 0; e < boundary_edges_.rows(); ++e) next_edge.emplace(boundary_edges_(e, 0), e);
  std::vector<char> used(boundary_edges_.rows(), 0);
  for (int start = 0; start < boundary_edges_.rows(); ++start) {
    if (used[start]) continue;
    std::vector<int> loop;
    int e = start;
    while (e >= 0 && !used[e]) {
      used[e] = 1;
      loop.push_back(boundary_edges_(e, 0));
      int next = -1;
      auto range = next_edge.equal_range(boundary_edges_(e, 1));
      for (auto it = range.first; it != range.second; ++it)
        if (!used[it->second]) {
          next = it->second;
          break;
        }
      e = next;
    }
    boundary_loops_.push_back(std::move(loop));
  }

  // Components by union-find over face vertices.
  std::vector<int> parent(num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 1; k < 3; ++k) {
      int a = FindRoot(parent, F_(f, 0)), b = FindRoot(parent, F_(f, k));
      if (a != b) parent[a] = b;
    }
  num_components_ = 0;
  for (int v = 0; v < num_vertices(); ++v) num_components_ += FindRoot(parent, v) == v;
}

void TriangleMesh::ComputeGeometry() {
  const int nf = num_faces();
  face_areas_.resize(nf);
  face_normals_.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double norm = n.norm();
    face_areas_(f) = 0.5 * norm;
    face_normals_.row(f) =
        norm > 0 ? Eigen::RowVector3d((n / norm).transpose()) : Eigen::RowVector3d::Zero();
  }
  total_area_ = face_areas_.sum();
  vertex_mass_ = LumpedMass(V_, F_);
}

int TriangleMesh::genus() const {
  const int b = static_cast<int>(boundary_loops_.size());
  return (2 * num_components_ - euler_characteristic() - b) / 2;
}

double TriangleMesh::bounding_box_diagonal() const {
  if (V_.rows() == 0) return 0.0;
  return (V_.colwise().maxCoeff() - V_.colwise().minCoeff()).norm();
}

double TriangleMesh::mean_edge_length() const {
  double sum = 0.0;
  for (int e = 0; e < edges_.rows(); ++e)
    sum += (V_.row(edges_(e, 0)) - V_.row(edges_(e, 1))).norm();
  return edges_.rows() > 0 ? sum / edges_.rows() : 0.0;
}

Eigen::VectorXd LumpedMass(const Vertices& V, const Faces& F) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(V.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double third = 0.5 * (b - a).cross(c - a).norm() / 3.0;
    for (int k = 0; k < 3; ++k) mass(F(f, k)) += third;
  }
  return mass;
}

Vertices Similarity::Apply(const Vertices& X) const {
  return ((X.rowwise() - center) * scale).eval();
}

Vertices Similarity::Inverse(const Vertices& X) const {
  return ((X / scale).rowwise() + center).eval();
}

Similarity UnitAreaSimilarity(const TriangleMesh& mesh) {
  const double area = mesh.total_area();
  if (!(area > 0)) throw InputError("mesh has zero total area; cannot normalise to unit area");
  Similarity s;
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::RowVector3d centroid =
        (mesh.V().row(mesh.F()(f, 0)) + mesh.V().row(mesh.F()(f, 1)) +
         mesh.V().row(mesh.F()(f, 2))) /
        3.0;
    c += mesh.face_areas()(f) * centroid;
  }
  s.center = c / area;
  s.scale = 1.0 / std::sqrt(area);
  return s;
}

}  // namespace libmatch
