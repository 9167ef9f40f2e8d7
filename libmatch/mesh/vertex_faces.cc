#include "libmatch/mesh/vertex_faces.h"

namespace libmatch {

VertexFaces::VertexFaces(const Faces& F, int num_vertices) : start(num_vertices + 1, 0) {
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j) ++start[F(f, j) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  faces.resize(start.back());
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j) faces[next[F(f, j)]++] = f;
}

}  // namespace libmatch
