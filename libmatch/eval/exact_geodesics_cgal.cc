#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <array>
#include <limits>
#include <string>

#include "libmatch/eval/exact_geodesics.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
using FaceIndex = Mesh::Face_index;

}  // namespace

struct ExactGeodesics::Impl {
  Mesh mesh;
  // CGAL orders a face's barycentric weights from its halfedge: corner_of[f][k] is the corner
  // (0..2, in our F row) of CGAL's k-th vertex of face f.
  std::vector<std::array<int, 3>> corner_of;
  std::unique_ptr<ShortestPath> paths;

  Impl(const Vertices& V, const Faces& F) {
    for (int i = 0; i < V.rows(); ++i) mesh.add_vertex(Kernel::Point_3(V(i, 0), V(i, 1), V(i, 2)));
    corner_of.resize(F.rows());
    for (int f = 0; f < F.rows(); ++f) {
      const FaceIndex face = mesh.add_face(Mesh::Vertex_index(F(f, 0)), Mesh::Vertex_index(F(f, 1)),
                                           Mesh::Vertex_index(F(f, 2)));
      if (face == Mesh::null_face())
        throw InputError("exact geodesics: face " + std::to_string(f) +
                         " cannot be added (non-manifold or inconsistently oriented mesh)");
      auto h = mesh.halfedge(face);
      for (int k = 0; k < 3; ++k) {
        const int v = static_cast<int>(mesh.source(h));
        corner_of[f][k] = F(f, 0) == v ? 0 : (F(f, 1) == v ? 1 : 2);
        h = mesh.next(h);
      }
    }
    paths = std::make_unique<ShortestPath>(mesh);
  }

  Traits::Barycentric_coordinates ToCgal(const SurfacePoint& p) const {
    const auto& c = corner_of[p.face];
    return {{p.bary(c[0]), p.bary(c[1]), p.bary(c[2])}};
  }

  void SetSource(const SurfacePoint& source) {
    if (source.face < 0 || source.face >= static_cast<int>(corner_of.size()))
      throw InputError("exact geodesics: source face " + std::to_string(source.face) +
                       " is not a face of the mesh");
    paths->remove_all_source_points();
    paths->add_source_point(FaceIndex(source.face), ToCgal(source));
    paths->build_sequence_tree();
  }

  double DistanceTo(const SurfacePoint& p) {
    const auto result = paths->shortest_distance_to_source_points(FaceIndex(p.face), ToCgal(p));
    if (result.second == paths->source_points_end() || !(result.first >= 0))
      return std::numeric_limits<double>::infinity();
    return CGAL::to_double(result.first);
  }
};

ExactGeodesics::ExactGeodesics(const TriangleMesh& mesh)
    : impl_(std::make_unique<Impl>(mesh.V(), mesh.F())) {}
ExactGeodesics::ExactGeodesics(const Vertices& V, const Faces& F)
    : impl_(std::make_unique<Impl>(V, F)) {}
ExactGeodesics::~ExactGeodesics() = default;

Eigen::VectorXd ExactGeodesics::Distances(const SurfacePoint& source,
                                          const std::vector<SurfacePoint>& targets) {
  impl_->SetSource(source);
  Eigen::VectorXd d(targets.size());
  for (size_t k = 0; k < targets.size(); ++k) {
    if (targets[k].face < 0 || targets[k].face >= static_cast<int>(impl_->corner_of.size()))
      throw InputError("exact geodesics: query face " + std::to_string(targets[k].face) +
                       " is not a face of the mesh");
    d(k) = impl_->DistanceTo(targets[k]);
  }
  return d;
}

Eigen::VectorXd ExactGeodesics::VertexDistances(const SurfacePoint& source) {
  impl_->SetSource(source);
  Eigen::VectorXd d(impl_->mesh.number_of_vertices());
  for (auto v : impl_->mesh.vertices()) {
    const auto result = impl_->paths->shortest_distance_to_source_points(v);
    d(static_cast<int>(v)) = result.second == impl_->paths->source_points_end()
                                 ? std::numeric_limits<double>::infinity()
                                 : CGAL::to_double(result.first);
  }
  return d;
}

double ExactGeodesicDistance(const TriangleMesh& mesh, const SurfacePoint& a,
                             const SurfacePoint& b) {
  ExactGeodesics geodesics(mesh);
  return geodesics.Distances(a, {b})(0);
}

}  // namespace libmatch
