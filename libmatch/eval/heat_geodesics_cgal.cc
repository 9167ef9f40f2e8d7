#include "libmatch/eval/heat_geodesics.h"

// Heat_method_3 solves its linear systems with Eigen only when this is defined.
#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <limits>
#include <string>

#include "libmatch/eval/ground_truth.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
using HeatIdt =
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh,
                                                           CGAL::Heat_method_3::Intrinsic_Delaunay>;
using HeatDirect =
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Direct>;

}  // namespace

struct HeatGeodesics::Impl {
  Mesh mesh;
  Mesh::Property_map<VertexIndex, double> distance;
  std::unique_ptr<HeatIdt> idt;
  std::unique_ptr<HeatDirect> direct;

  Impl(const TriangleMesh& m, bool intrinsic_delaunay) {
    const Vertices& V = m.V();
    const Faces& F = m.F();
    for (int i = 0; i < V.rows(); ++i) mesh.add_vertex(Kernel::Point_3(V(i, 0), V(i, 1), V(i, 2)));
    for (int f = 0; f < F.rows(); ++f)
      if (mesh.add_face(VertexIndex(F(f, 0)), VertexIndex(F(f, 1)), VertexIndex(F(f, 2))) ==
          Mesh::null_face())
        throw InputError("heat geodesics: face " + std::to_string(f) +
                         " cannot be added (non-manifold or inconsistently oriented mesh)");
    distance = mesh.add_property_map<VertexIndex, double>("v:libmatch_distance", 0.0).first;
    if (intrinsic_delaunay)
      idt = std::make_unique<HeatIdt>(mesh);
    else
      direct = std::make_unique<HeatDirect>(mesh);
  }

  template <typename Solver>
  void Solve(Solver& solver, int source) {
    solver.clear_sources();
    solver.add_source(VertexIndex(source));
    solver.estimate_geodesic_distances(distance);
  }
};

HeatGeodesics::HeatGeodesics(const TriangleMesh& mesh, bool intrinsic_delaunay)
    : impl_(std::make_unique<Impl>(mesh, intrinsic_delaunay)), V_(mesh.V()), F_(mesh.F()) {}
HeatGeodesics::~HeatGeodesics() = default;

Eigen::VectorXd HeatGeodesics::VertexDistances(int source) {
  if (source < 0 || source >= V_.rows())
    throw InputError("heat geodesics: source vertex " + std::to_string(source) +
                     " is out of range");
  if (impl_->idt)
    impl_->Solve(*impl_->idt, source);
  else
    impl_->Solve(*impl_->direct, source);
  Eigen::VectorXd d(V_.rows());
  for (int i = 0; i < V_.rows(); ++i) d(i) = impl_->distance[VertexIndex(i)];
  return d;
}

Eigen::VectorXd HeatGeodesics::Distances(const SurfacePoint& source,
                                         const std::vector<SurfacePoint>& targets) {
  if (source.face < 0 || source.face >= F_.rows())
    throw InputError("heat geodesics: source face " + std::to_string(source.face) +
                     " is out of range");
  for (const SurfacePoint& t : targets)
    if (t.face < 0 || t.face >= F_.rows())
      throw InputError("heat geodesics: query face " + std::to_string(t.face) + " is out of range");
  auto interpolate = [&](const Eigen::VectorXd& field, const SurfacePoint& p) {
    return p.bary(0) * field(F_(p.face, 0)) + p.bary(1) * field(F_(p.face, 1)) +
           p.bary(2) * field(F_(p.face, 2));
  };
  Eigen::VectorXd out(targets.size());
  const int vertex = VertexOfSurfacePoint(source, F_);
  if (vertex >= 0) {
    const Eigen::VectorXd field = VertexDistances(vertex);
    for (size_t k = 0; k < targets.size(); ++k) out(k) = interpolate(field, targets[k]);
    return out;
  }
  // Corner rule for a source inside a face (see the header).
  out.setConstant(std::numeric_limits<double>::infinity());
  const Eigen::RowVector3d p = source.Evaluate(V_, F_);
  for (int k = 0; k < 3; ++k) {
    const int corner = F_(source.face, k);
    const double offset = (V_.row(corner) - p).norm();
    const Eigen::VectorXd field = VertexDistances(corner);
    for (size_t j = 0; j < targets.size(); ++j)
      out(j) = std::min(out(j), offset + interpolate(field, targets[j]));
  }
  // A target in the source's own face is reached in a straight line.
  for (size_t j = 0; j < targets.size(); ++j)
    if (targets[j].face == source.face) out(j) = (targets[j].Evaluate(V_, F_) - p).norm();
  return out;
}

}  // namespace libmatch
