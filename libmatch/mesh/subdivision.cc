#include "libmatch/mesh/subdivision.h"

#include <algorithm>
#include <unordered_map>

namespace libmatch {

TriangleMesh MidpointSubdivide(const TriangleMesh& mesh) {
  const int n = mesh.num_vertices();
  const Eigen::MatrixX2i& E = mesh.edges();
  auto key = [n](int a, int b) {
    return static_cast<long long>(std::min(a, b)) * n + std::max(a, b);
  };
  std::unordered_map<long long, int> midpoint;
  midpoint.reserve(static_cast<size_t>(E.rows()) * 2);
  Vertices V(n + E.rows(), 3);
  V.topRows(n) = mesh.V();
  for (int e = 0; e < E.rows(); ++e) {
    V.row(n + e) = 0.5 * (mesh.V().row(E(e, 0)) + mesh.V().row(E(e, 1)));
    midpoint.emplace(key(E(e, 0), E(e, 1)), n + e);
  }
  const Faces& F = mesh.F();
  Faces G(4 * F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const int ab = midpoint.at(key(a, b)), bc = midpoint.at(key(b, c)), ca = midpoint.at(key(c, a));
    G.row(4 * f + 0) << a, ab, ca;
    G.row(4 * f + 1) << ab, b, bc;
    G.row(4 * f + 2) << ca, bc, c;
    G.row(4 * f + 3) << ab, bc, ca;
  }
  return TriangleMesh(std::move(V), std::move(G));
}

}  // namespace libmatch
