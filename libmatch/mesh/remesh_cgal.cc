#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include "libmatch/mesh/remesh.h"
#include "libmatch/util/error.h"

namespace libmatch {

MeshData IsotropicRemesh(const Vertices& V, const Faces& F, double target_edge_length,
                         int iterations) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  if (!(target_edge_length > 0)) throw InputError("remeshing needs a positive target edge length");
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(V.rows());
  for (int i = 0; i < V.rows(); ++i)
    vertex[i] = mesh.add_vertex(Kernel::Point_3(V(i, 0), V(i, 1), V(i, 2)));
  for (int f = 0; f < F.rows(); ++f)
    if (mesh.add_face(vertex[F(f, 0)], vertex[F(f, 1)], vertex[F(f, 2)]) == Mesh::null_face())
      throw InputError("remeshing: face " + std::to_string(f) +
                       " cannot be added (non-manifold input)");
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
      faces(mesh), target_edge_length, mesh,
      CGAL::parameters::number_of_iterations(iterations).protect_constraints(false));
  mesh.collect_garbage();

  MeshData out;
  out.V.resize(mesh.number_of_vertices(), 3);
  out.F.resize(mesh.number_of_faces(), 3);
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Kernel::Point_3& p = mesh.point(v);
    out.V.row(static_cast<int>(v)) << p.x(), p.y(), p.z();
  }
  int f = 0;
  for (Mesh::Face_index face : mesh.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(face), mesh))
      out.F(f, k++) = static_cast<int>(v);
    ++f;
  }
  return out;
}

}  // namespace libmatch
