#include "libmatch/multiscale/prolongation.h"

#include "libmatch/projection/projector.h"

namespace libmatch {

Vertices ProlongPositions(const MeshLevel& level, const Vertices& Y_coarse) {
  return level.finer_on_this.Apply(Y_coarse, level.mesh.F());
}

SurfaceMap ProlongMap(const MeshLevel& source_level, const TriangleMesh& coarse_target,
                      const TriangleMesh& finer_target, const SurfaceMap& P_coarse, int threads) {
  const Vertices images = P_coarse.Apply(coarse_target.V(), coarse_target.F());  // #Vc×3
  return ProjectOnce(ProlongPositions(source_level, images), finer_target.V(), finer_target.F(),
                     threads);
}

SurfaceMap RestrictMap(const Eigen::VectorXi& finer_ids, const TriangleMesh& finer_target,
                       const TriangleMesh& coarse_target, const SurfaceMap& P_finer, int threads) {
  const Vertices images = P_finer.Apply(finer_target.V(), finer_target.F());  // #V_finer×3
  Vertices at_coarse(finer_ids.size(), 3);
  for (int c = 0; c < at_coarse.rows(); ++c) at_coarse.row(c) = images.row(finer_ids(c));
  return ProjectOnce(at_coarse, coarse_target.V(), coarse_target.F(), threads);
}

}  // namespace libmatch
