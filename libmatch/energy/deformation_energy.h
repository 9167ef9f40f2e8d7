// Whole-mesh discrete-shell energy W_def(X, Y) = α W_mem + η W_bnd (paper eq. 2), evaluated as
// given (no rescaling). X is `rest` (connectivity + rest geometry), Y the deformed positions.
#pragma once

#include <vector>

#include "libmatch/energy/elastic_params.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct DeformationEnergies {
  double membrane = 0;       // W_mem = Σ_t â_t W(G_t), unweighted
  double bending = 0;        // W_bnd of params.bending over admissible hinges, unweighted
  double total = 0;          // W_def = alpha·membrane + eta·bending
  int admissible_edges = 0;  // hinges whose two deformed triangles are non-degenerate
};

// rest: X (#V vertices, every rest triangle of positive area); Y: #V×3 deformed positions.
// Throws InputError on a size mismatch, non-finite Y, a zero-area rest triangle or bad params.
DeformationEnergies DeformationEnergy(const TriangleMesh& rest, const Vertices& Y,
                                      const ElasticParams& params);

// The admissible-edge mask of paper §5.2: entry h is 1 iff both deformed triangles of
// rest.hinges()[h] have area above kDegenerateAreaRatio (bending.h) times their rest area.
std::vector<char> AdmissibleHinges(const TriangleMesh& rest, const Vertices& Y);

}  // namespace libmatch
