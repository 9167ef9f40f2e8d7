#include "libmatch/mesh/reorder.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <string>
#include <tuple>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// The low 21 bits of x spread to every third bit of the result.
std::uint64_t SpreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

std::vector<int> Inverse(const std::vector<int>& permutation) {
  std::vector<int> inverse(permutation.size());
  for (size_t i = 0; i < permutation.size(); ++i) inverse[permutation[i]] = static_cast<int>(i);
  return inverse;
}

}  // namespace

std::vector<std::uint64_t> MortonCodes(const Vertices& V) {
  std::vector<std::uint64_t> codes(V.rows());
  if (V.rows() == 0) return codes;
  const Eigen::RowVector3d lo = V.colwise().minCoeff();
  const double extent = (V.colwise().maxCoeff() - lo).maxCoeff();
  const double cells = static_cast<double>((1 << 21) - 1);
  const double scale = extent > 0 ? cells / extent : 0.0;
  for (int i = 0; i < V.rows(); ++i) {
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double q = std::clamp((V(i, k) - lo(k)) * scale, 0.0, cells);
      code |= SpreadBits(static_cast<std::uint64_t>(q)) << k;
    }
    codes[i] = code;
  }
  return codes;
}

MeshReordering MeshReordering::Identity(const TriangleMesh& mesh) {
  MeshReordering r;
  r.old_vertex_.resize(mesh.num_vertices());
  std::iota(r.old_vertex_.begin(), r.old_vertex_.end(), 0);
  r.new_vertex_ = r.old_vertex_;
  r.old_face_.resize(mesh.num_faces());
  std::iota(r.old_face_.begin(), r.old_face_.end(), 0);
  r.new_face_ = r.old_face_;
  r.rotation_.assign(mesh.num_faces(), 0);
  return r;
}

MeshReordering MeshReordering::Spatial(const TriangleMesh& mesh) {
  const Vertices& V = mesh.V();
  const Faces& F = mesh.F();
  MeshReordering r;

  const std::vector<std::uint64_t> codes = MortonCodes(V);
  r.old_vertex_.resize(mesh.num_vertices());
  std::iota(r.old_vertex_.begin(), r.old_vertex_.end(), 0);
  std::sort(r.old_vertex_.begin(), r.old_vertex_.end(), [&](int a, int b) {
    return std::make_tuple(codes[a], V(a, 0), V(a, 1), V(a, 2), a) <
           std::make_tuple(codes[b], V(b, 0), V(b, 1), V(b, 2), b);
  });
  r.new_vertex_ = Inverse(r.old_vertex_);

  // Faces by their corners in the new numbering, sorted; in a manifold mesh no two faces share
  // all three corners, so the order does not depend on the input face order.
  std::vector<std::array<int, 3>> sorted(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    sorted[f] = {r.new_vertex_[F(f, 0)], r.new_vertex_[F(f, 1)], r.new_vertex_[F(f, 2)]};
    std::sort(sorted[f].begin(), sorted[f].end());
  }
  r.old_face_.resize(mesh.num_faces());
  std::iota(r.old_face_.begin(), r.old_face_.end(), 0);
  std::sort(r.old_face_.begin(), r.old_face_.end(),
            [&](int a, int b) { return std::tie(sorted[a], a) < std::tie(sorted[b], b); });
  r.new_face_ = Inverse(r.old_face_);

  r.rotation_.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int old = r.old_face_[f];
    int first = 0;  // the corner with the smallest new id
    for (int k = 1; k < 3; ++k)
      if (r.new_vertex_[F(old, k)] < r.new_vertex_[F(old, first)]) first = k;
    r.rotation_[f] = static_cast<unsigned char>(first);
  }
  return r;
}

TriangleMesh MeshReordering::Apply(const TriangleMesh& mesh) const {
  if (mesh.num_vertices() != num_vertices() || mesh.num_faces() != num_faces())
    throw InputError("MeshReordering::Apply: the mesh has " + std::to_string(mesh.num_vertices()) +
                     " vertices and " + std::to_string(mesh.num_faces()) +
                     " faces, the reordering " + std::to_string(num_vertices()) + " and " +
                     std::to_string(num_faces()));
  Faces F(num_faces(), 3);
  for (int f = 0; f < num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      F(f, k) = new_vertex_[mesh.F()(old_face_[f], (k + rotation_[f]) % 3)];
  return TriangleMesh(RowsToReordered(mesh.V()), std::move(F));
}

Vertices MeshReordering::RowsToReordered(const Vertices& original) const {
  Vertices out(original.rows(), 3);
  for (int i = 0; i < original.rows(); ++i) out.row(i) = original.row(old_vertex_[i]);
  return out;
}

Vertices MeshReordering::RowsToOriginal(const Vertices& reordered) const {
  Vertices out(reordered.rows(), 3);
  for (int i = 0; i < reordered.rows(); ++i) out.row(old_vertex_[i]) = reordered.row(i);
  return out;
}

SurfacePoint MeshReordering::PointToReordered(const SurfacePoint& original) const {
  SurfacePoint p;
  p.face = new_face_[original.face];
  for (int k = 0; k < 3; ++k) p.bary(k) = original.bary((k + rotation_[p.face]) % 3);
  return p;
}

SurfacePoint MeshReordering::PointToOriginal(const SurfacePoint& reordered) const {
  SurfacePoint p;
  p.face = old_face_[reordered.face];
  for (int k = 0; k < 3; ++k) p.bary((k + rotation_[reordered.face]) % 3) = reordered.bary(k);
  return p;
}

SurfaceMap MapToReordered(const SurfaceMap& original, const MeshReordering& rows,
                          const MeshReordering& faces) {
  if (original.size() != rows.num_vertices())
    throw InputError("the map has " + std::to_string(original.size()) + " rows, the mesh " +
                     std::to_string(rows.num_vertices()) + " vertices");
  std::vector<SurfacePoint> points(original.size());
  for (int i = 0; i < original.size(); ++i) {
    const SurfacePoint& p = original[rows.OriginalVertex(i)];
    if (p.face < 0 || p.face >= faces.num_faces())
      throw InputError("map row " + std::to_string(rows.OriginalVertex(i)) + " names face " +
                       std::to_string(p.face) + " outside [0, " +
                       std::to_string(faces.num_faces()) + ")");
    points[i] = faces.PointToReordered(p);
  }
  return SurfaceMap(std::move(points));
}

SurfaceMap MapToOriginal(const SurfaceMap& reordered, const MeshReordering& rows,
                         const MeshReordering& faces) {
  std::vector<SurfacePoint> points(reordered.size());
  for (int i = 0; i < reordered.size(); ++i)
    points[rows.OriginalVertex(i)] = faces.PointToOriginal(reordered[i]);
  return SurfaceMap(std::move(points));
}

}  // namespace libmatch
