#include "libmatch/synthetic/deformed_pair.h"

#include <cmath>

#include "libmatch/mesh/remesh.h"
#include "libmatch/projection/projector.h"

namespace libmatch {

Vertices ExampleDeformation(const Vertices& X) {
  Vertices Y(X.rows(), 3);
  for (int i = 0; i < X.rows(); ++i) {
    const double x = X(i, 0), y = X(i, 1), z = X(i, 2);
    Y.row(i) << 1.25 * x, 0.9 * y + 0.12 * z * z, 0.85 * z + 0.05 * std::sin(4.0 * y);
  }
  return Y;
}

SyntheticPair MakeDeformedRemeshedPair(const TriangleMesh& base,
                                       const std::function<Vertices(const Vertices&)>& deform,
                                       double source_edge, double target_edge, int threads) {
  const Vertices deformed_base = deform(base.V());
  auto remesh = [](const Vertices& V, const Faces& F, double edge) {
    if (edge <= 0) return TriangleMesh(V, F);
    MeshData m = IsotropicRemesh(V, F, edge);
    return TriangleMesh(std::move(m.V), std::move(m.F));
  };
  SyntheticPair pair{remesh(base.V(), base.F(), source_edge),
                     remesh(deformed_base, base.F(), target_edge),
                     {},
                     {}};

  // Source vertex → its place on the base (face, barycentrics) → the same place on the deformed
  // base → the closest point of the remeshed target.
  const SurfaceMap on_base = ProjectOnce(pair.source.V(), base.V(), base.F(), threads);
  pair.ground_truth = ProjectOnce(on_base.Apply(deformed_base, base.F()), pair.target.V(),
                                  pair.target.F(), threads);
  const SurfaceMap on_deformed = ProjectOnce(pair.target.V(), deformed_base, base.F(), threads);
  pair.ground_truth_reverse =
      ProjectOnce(on_deformed.Apply(base.V(), base.F()), pair.source.V(), pair.source.F(), threads);
  return pair;
}

}  // namespace libmatch
