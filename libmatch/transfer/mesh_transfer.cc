#include "libmatch/transfer/mesh_transfer.h"

#include <string>

#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

MeshTransfer::MeshTransfer(const TriangleMesh& source, const Vertices& mesh_vertices, int threads)
    : source_faces_(source.F()), source_vertices_(source.num_vertices()), threads_(threads) {
  if (!mesh_vertices.allFinite())
    throw InputError("mesh transfer: the mesh has a non-finite vertex");
  const SurfaceMap on_source = ProjectOnce(mesh_vertices, source.V(), source.F(), threads);
  locations_ = on_source.points();
  for (int i = 0; i < mesh_vertices.rows(); ++i)
    max_snap_distance_ =
        std::max(max_snap_distance_,
                 (locations_[i].Evaluate(source.V(), source.F()) - mesh_vertices.row(i)).norm());
}

Vertices MeshTransfer::Carry(const SurfaceMap& P, const TriangleMesh& target) const {
  if (P.size() != source_vertices_)
    throw InputError("mesh transfer: the map has " + std::to_string(P.size()) +
                     " rows, the source " + std::to_string(source_vertices_) + " vertices");
  P.Check(target.num_faces(), 1e-6);
  const Vertices images = P.Apply(target.V(), target.F());  // P(v) for every source vertex
  Vertices blended(static_cast<int>(locations_.size()), 3);
  for (size_t i = 0; i < locations_.size(); ++i)
    blended.row(i) = locations_[i].Evaluate(images, source_faces_);
  const SurfaceMap on_target = ProjectOnce(blended, target.V(), target.F(), threads_);
  Vertices out(blended.rows(), 3);
  for (int i = 0; i < out.rows(); ++i) out.row(i) = on_target[i].Evaluate(target.V(), target.F());
  return out;
}

Vertices TransferMeshVertices(const TriangleMesh& source, const Vertices& mesh_vertices,
                              const SurfaceMap& P, const TriangleMesh& target) {
  return MeshTransfer(source, mesh_vertices).Carry(P, target);
}

}  // namespace libmatch
