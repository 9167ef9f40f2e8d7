#include "libmatch/init/landmark_distances.h"

#include "libmatch/mesh/edge_path_distances.h"

namespace libmatch {

Eigen::MatrixXd LandmarkEdgeDistances(const Vertices& V, const Faces& F,
                                      const std::vector<int>& landmarks) {
  return EdgePathDistances(V, F, landmarks);
}

}  // namespace libmatch
