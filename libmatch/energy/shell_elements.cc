#include "libmatch/energy/shell_elements.h"

#include <string>

#include "libmatch/energy/internal/element_terms.h"
#include "libmatch/util/error.h"

namespace libmatch {

ShellElements::ShellElements(const TriangleMesh& rest) : num_vertices(rest.num_vertices()) {
  const Vertices& X = rest.V();
  const Faces& F = rest.F();
  triangles.reserve(F.rows());
  membrane.reserve(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    triangles.push_back({F(f, 0), F(f, 1), F(f, 2)});
    try {
      membrane.emplace_back(X.row(F(f, 0)).transpose(), X.row(F(f, 1)).transpose(),
                            X.row(F(f, 2)).transpose());
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + ": face " + std::to_string(f));
    }
  }
  hinges.reserve(rest.hinges().size());
  bending.reserve(rest.hinges().size());
  for (const Hinge& h : rest.hinges()) {
    hinges.push_back({h.v0, h.v1, h.opp0, h.opp1});
    bending.emplace_back(X.row(h.v0).transpose(), X.row(h.v1).transpose(),
                         X.row(h.opp0).transpose(), X.row(h.opp1).transpose());
  }
}

void AddShellEnergy(ceres::Problem* problem, const ShellElements& elements,
                    const ElasticParams& params, double* y, const std::vector<char>* admissible) {
  params.Check();
  if (admissible != nullptr && admissible->size() != elements.hinges.size())
    throw InputError("AddShellEnergy: admissible mask has " + std::to_string(admissible->size()) +
                     " entries, expected one per hinge (" + std::to_string(elements.hinges.size()) +
                     ")");
  internal::AddFamilyBlocks(internal::MembraneTerm(&elements, params), y, problem);
  internal::AddFamilyBlocks(internal::DirichletTerm(&elements, params), y,
                            problem);  // harmonic model
  internal::AddFamilyBlocks(internal::BendingTerm(&elements, params, admissible), y, problem);
}

void AddShellEnergy(ceres::Problem* problem, const TriangleMesh& rest, const ElasticParams& params,
                    double* y) {
  AddShellEnergy(problem, ShellElements(rest), params, y);
}

std::vector<char> AdmissibleHinges(const ShellElements& elements, const double* y) {
  std::vector<char> mask(elements.hinges.size());
  for (size_t h = 0; h < elements.hinges.size(); ++h) {
    const auto& v = elements.hinges[h];
    double n0[3], n1[3], e[3];
    mask[h] = bending_internal::HingeNormals(y + 3 * v[0], y + 3 * v[1], y + 3 * v[2], y + 3 * v[3],
                                             elements.bending[h].min_norm0_sq,
                                             elements.bending[h].min_norm1_sq, n0, n1, e);
  }
  return mask;
}

}  // namespace libmatch
