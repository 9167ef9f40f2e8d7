#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <string>

#include "libmatch/multiscale/edge_collapse.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
namespace SMS = CGAL::Surface_mesh_simplification;

using Quadrics = SMS::GarlandHeckbert_plane_policies<Mesh, Kernel>;

// Half-edge collapse: the merged vertex takes the position of one endpoint — a kept vertex if
// either is one (none when both are), else a boundary vertex over an interior one, else (both of
// the same kind) the one where the summed quadric of both endpoints is smaller (with `quadrics`),
// or v0.
class EndpointPlacement {
 public:
  EndpointPlacement(const std::vector<char>* keep, const Quadrics* quadrics)
      : keep_(keep), quadrics_(quadrics) {}
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const {
    const bool keep0 = Kept(profile.v0()), keep1 = Kept(profile.v1());
    if (keep0 && keep1) return boost::none;
    if (keep0) return profile.p0();
    if (keep1) return profile.p1();
    const bool border0 = CGAL::is_border(profile.v0(), profile.surface_mesh()) != boost::none;
    const bool border1 = CGAL::is_border(profile.v1(), profile.surface_mesh()) != boost::none;
    if (border0 != border1) return border1 ? profile.p1() : profile.p0();
    if (!quadrics_) return profile.p0();
    const Eigen::Matrix4d q =
        get(quadrics_->vcm(), profile.v0()) + get(quadrics_->vcm(), profile.v1());
    auto error = [&q](const typename Profile::Point& p) {
      const Eigen::Vector4d h(p.x(), p.y(), p.z(), 1.0);
      return h.dot(q * h);
    };
    return error(profile.p1()) < error(profile.p0()) ? profile.p1() : profile.p0();
  }

 private:
  bool Kept(VertexIndex v) const { return (*keep_)[static_cast<std::size_t>(v)] != 0; }
  const std::vector<char>* keep_;  // per input vertex (indices stay valid until collect_garbage)
  const Quadrics* quadrics_;       // null: the edge-length cost
};

// Quadric error at the placement plus kTieBreak × the squared edge length: on curved parts the
// quadric decides; where it vanishes (flat regions) the shortest edges go first, keeping the
// triangles well shaped instead of leaving slivers. The error of moving an endpoint across a
// surface of curvature κ grows as L⁴κ², so the added term matters only where L²κ² ≲ kTieBreak.
class QuadricCost {
 public:
  using Update_tag = CGAL::Tag_true;  // edge_collapse calls initialize and update_after_collapse
  explicit QuadricCost(const Quadrics* quadrics) : quadrics_(quadrics) {}
  template <typename VertexPointMap, typename Traits>
  void initialize(const Mesh& mesh, const VertexPointMap vpm, const Traits& traits) const {
    quadrics_->initialize(mesh, vpm, traits);
  }
  template <typename Profile, typename VertexDescriptor>
  void update_after_collapse(const Profile& profile, const VertexDescriptor v) const {
    quadrics_->update_after_collapse(profile, v);
  }
  template <typename Profile>
  boost::optional<typename Profile::FT> operator()(
      const Profile& profile, const boost::optional<typename Profile::Point>& placement) const {
    const boost::optional<typename Profile::FT> error = (*quadrics_)(profile, placement);
    if (!error) return error;
    return *error + kTieBreak * CGAL::squared_distance(profile.p0(), profile.p1());
  }

 private:
  static constexpr double kTieBreak = 1e-2;
  const Quadrics* quadrics_;
};

// Stops once the live vertex count reaches the target.
class VertexCountStop {
 public:
  VertexCountStop(const Mesh* mesh, std::size_t target) : mesh_(mesh), target_(target) {}
  template <typename F, typename Profile>
  bool operator()(const F&, const Profile&, std::size_t, std::size_t) const {
    return mesh_->number_of_vertices() <= target_;
  }

 private:
  const Mesh* mesh_;
  std::size_t target_;
};

// Tracks which input vertex each surviving vertex sits on, and which vertices are kept: the
// survivor of a collapse inherits the origin (and the keep flag) of the endpoint whose position it
// took.
struct OriginVisitor : SMS::Edge_collapse_visitor_base<Mesh> {
  std::vector<int>* origin;
  std::vector<char>* keep;
  template <typename Profile>
  void OnCollapsed(const Profile& profile, VertexIndex survivor) {
    const bool took_p0 = profile.surface_mesh().point(survivor) == profile.p0();
    const VertexIndex from = took_p0 ? profile.v0() : profile.v1();
    const std::size_t s = static_cast<std::size_t>(survivor), f = static_cast<std::size_t>(from);
    (*origin)[s] = (*origin)[f];
    (*keep)[s] = (*keep)[f];
  }
};

}  // namespace

CollapsedMesh CollapseEdges(const Vertices& V, const Faces& F, int target_vertices,
                            const std::vector<int>& keep, CollapseCost cost) {
  if (target_vertices < 3) throw InputError("simplification needs a target of at least 3 vertices");
  Mesh mesh;
  std::vector<VertexIndex> vertex(V.rows());
  for (int i = 0; i < V.rows(); ++i)
    vertex[i] = mesh.add_vertex(Kernel::Point_3(V(i, 0), V(i, 1), V(i, 2)));
  for (int f = 0; f < F.rows(); ++f)
    if (mesh.add_face(vertex[F(f, 0)], vertex[F(f, 1)], vertex[F(f, 2)]) == Mesh::null_face())
      throw InputError("simplification: face " + std::to_string(f) +
                       " cannot be added (non-manifold input)");
  std::vector<char> kept(V.rows(), 0);
  for (int k : keep) {
    if (k < 0 || k >= V.rows())
      throw InputError("simplification: kept vertex " + std::to_string(k) + " is outside [0, " +
                       std::to_string(V.rows()) + ")");
    kept[k] = 1;
  }
  std::vector<int> origin(V.rows());
  for (int i = 0; i < V.rows(); ++i) origin[i] = i;

  if (static_cast<int>(mesh.number_of_vertices()) > target_vertices) {
    OriginVisitor visitor;
    visitor.origin = &origin;
    visitor.keep = &kept;
    const VertexCountStop stop(&mesh, static_cast<std::size_t>(target_vertices));
    if (cost == CollapseCost::kQuadric) {
      // The policies' cost is the quadric evaluated at the placement, here the endpoint kept; it
      // owns the per-vertex quadrics (summed on every collapse), which the placement reads.
      const Quadrics quadrics(mesh);
      SMS::edge_collapse(mesh, stop,
                         CGAL::parameters::get_cost(QuadricCost(&quadrics))
                             .get_placement(SMS::Bounded_normal_change_placement<EndpointPlacement>(
                                 EndpointPlacement(&kept, &quadrics)))
                             .visitor(visitor));
    } else {
      SMS::edge_collapse(mesh, stop,
                         CGAL::parameters::get_cost(SMS::Edge_length_cost<Mesh>())
                             .get_placement(SMS::Bounded_normal_change_placement<EndpointPlacement>(
                                 EndpointPlacement(&kept, nullptr)))
                             .visitor(visitor));
    }
  }

  // Compact: live vertices in increasing order of their index.
  CollapsedMesh out;
  std::vector<int> compact(V.rows(), -1);
  out.V.resize(mesh.number_of_vertices(), 3);
  out.input_vertex.resize(mesh.number_of_vertices());
  int n = 0;
  for (VertexIndex v : mesh.vertices()) {
    const Kernel::Point_3& p = mesh.point(v);
    out.V.row(n) << p.x(), p.y(), p.z();
    out.input_vertex(n) = origin[static_cast<std::size_t>(v)];
    compact[static_cast<std::size_t>(v)] = n++;
  }
  out.F.resize(mesh.number_of_faces(), 3);
  int f = 0;
  for (Mesh::Face_index face : mesh.faces()) {
    int k = 0;
    for (VertexIndex v : vertices_around_face(mesh.halfedge(face), mesh))
      out.F(f, k++) = compact[static_cast<std::size_t>(v)];
    ++f;
  }
  return out;
}

}  // namespace libmatch
