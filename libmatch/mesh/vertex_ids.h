// Range check for vertex ids handed in by a caller (vertex maps, landmark lists, warm starts):
// one pass at a function's entry, so the loops after it may index without checking.
#pragma once

#include <Eigen/Core>

namespace libmatch {

// ids  #I vertex ids of a mesh with num_vertices vertices. Throws InputError
// "<what>: entry i is v, outside [0, num_vertices)" for the first id out of range.
void CheckVertexIds(const Eigen::Ref<const Eigen::VectorXi>& ids, Eigen::Index num_vertices,
                    const char* what);

}  // namespace libmatch
