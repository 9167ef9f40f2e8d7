#include "libmatch/energy/deformation_energy.h"

#include <cmath>
#include <string>

#include "libmatch/energy/internal/step_terms.h"
#include "libmatch/energy/shell_elements.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void CheckDeformed(const TriangleMesh& rest, const Vertices& Y) {
  if (Y.rows() != rest.num_vertices())
    throw InputError("deformed positions have " + std::to_string(Y.rows()) +
                     " vertices, the rest mesh " + std::to_string(rest.num_vertices()));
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
  const internal::StepTerms terms(std::make_shared<const ShellElements>(rest), unit);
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
  return AdmissibleHinges(ShellElements(rest), Y.data());
}

}  // namespace libmatch
