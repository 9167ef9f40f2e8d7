#include "libmatch/mesh/vertex_ids.h"

#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

void CheckVertexIds(const Eigen::Ref<const Eigen::VectorXi>& ids, Eigen::Index num_vertices,
                    const char* what) {
  // Bounds first (two reductions); the scan for the offending entry runs only when there is one.
  if (ids.size() == 0 || (ids.minCoeff() >= 0 && ids.maxCoeff() < num_vertices)) return;
  for (Eigen::Index i = 0; i < ids.size(); ++i)
    if (ids(i) < 0 || ids(i) >= num_vertices)
      throw InputError(std::string(what) + ": entry " + std::to_string(i) + " is " +
                       std::to_string(ids(i)) + ", outside [0, " + std::to_string(num_vertices) +
                       ")");
}

}  // namespace libmatch
