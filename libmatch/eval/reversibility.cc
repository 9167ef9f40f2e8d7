#include "libmatch/eval/reversibility.h"

#include <cmath>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// ‖A − B‖_M at unit area: the squared norm scales with length⁴ (mass · length²), so divide by area.
double MassNorm(const Vertices& A, const Vertices& B, const Eigen::VectorXd& mass, double area) {
  return std::sqrt((mass.array() * (A - B).rowwise().squaredNorm().array()).sum()) / area;
}

}  // namespace

Reversibility ComputeReversibility(const TriangleMesh& source, const TriangleMesh& target,
                                   const SurfaceMap& P, const SurfaceMap& Q) {
  if (P.size() != source.num_vertices())
    throw InputError("reversibility: P has " + std::to_string(P.size()) +
                     " rows but the source has " + std::to_string(source.num_vertices()) +
                     " vertices");
  if (Q.size() != target.num_vertices())
    throw InputError("reversibility: Q has " + std::to_string(Q.size()) +
                     " rows but the target has " + std::to_string(target.num_vertices()) +
                     " vertices");
  P.Check(target.num_faces(), 1e-6);
  Q.Check(source.num_faces(), 1e-6);
  if (!(source.total_area() > 0.0) || !(target.total_area() > 0.0))
    throw InputError("reversibility: a mesh has zero area");
  Reversibility r;
  const Vertices PXt = P.Apply(target.V(), target.F());  // #V×3, on the target
  const Vertices QPXt = Q.Apply(PXt, source.F());        // #Ṽ×3
  r.target_round_trip = MassNorm(QPXt, target.V(), target.vertex_mass(), target.total_area());
  const Vertices QX = Q.Apply(source.V(), source.F());  // #Ṽ×3, on the source
  const Vertices PQX = P.Apply(QX, target.F());         // #V×3
  r.source_round_trip = MassNorm(PQX, source.V(), source.vertex_mass(), source.total_area());
  return r;
}

}  // namespace libmatch
