#include "libmatch/energy/deformation_energy.h"

#include <cmath>
#include <string>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/step_terms.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void CheckDeformed(const TriangleMesh& rest, const Vertices& Y) {
  if (Y.rows() != rest.num_vertices())
    throw InputError("deformed positions have " + std::to_string(Y.rows()) + " vertices, the rest mesh " +
                     std::to_string(rest.num_vertices()));
  for (int i = 0; i < Y.rows(); ++i)
    if (!Y.row(i).allFinite())
      throw InputError("deformed vertex " + std::to_string(i) + " is not finite");
}

}  // namespace

DeformationEnergies DeformationEnergy(const TriangleMesh& rest, const Vertices& Y,
                                      const ElasticParams& params) {
  params.Check();
  CheckDeformed(rest, Y);
  ElasticParams unit = params;  // evaluate the unweighted terms, weight afterwards
  unit.alpha = 1.0;
  unit.eta = 1.0;
  const internal::StepTerms terms(rest, unit);
  const StepEnergies e = internal::EvaluateTerms(terms, Y.data());
  DeformationEnergies out;
  out.membrane = e.membrane;
  out.bending = e.bending;
  out.total = params.alpha * e.membrane + params.eta * e.bending;
  out.admissible_edges = e.admissible_edges;
  return out;
}

std::vector<char> AdmissibleHinges(const TriangleMesh& rest, const Vertices& Y) {
  CheckDeformed(rest, Y);
  std::vector<char> mask;
  mask.reserve(rest.hinges().size());
  for (const Hinge& h : rest.hinges()) {
    const BendingRest r(rest.V().row(h.v0).transpose(), rest.V().row(h.v1).transpose(),
                        rest.V().row(h.opp0).transpose(), rest.V().row(h.opp1).transpose());
    double n0[3], n1[3], e[3];
    mask.push_back(bending_internal::HingeNormals(&Y(h.v0, 0), &Y(h.v1, 0), &Y(h.opp0, 0),
                                                  &Y(h.opp1, 0), r.min_norm0_sq, r.min_norm1_sq,
                                                  n0, n1, e));
  }
  return mask;
}

}  // namespace libmatch
