// The cotangent Laplacian (stiffness matrix) of a triangle mesh, in a form that stays finite on
// meshes with near-degenerate triangles.
#pragma once

#include <Eigen/SparseCore>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct CotangentLaplacianOptions {
  // Cotangents are clamped to [−max_cotangent, max_cotangent] (corner angles below ~0.06° or above
  // ~179.94° for the default): a sliver then contributes a large but finite weight instead of an
  // infinite or NaN one. The clamp changes nothing on well-shaped triangles.
  double max_cotangent = 1e3;
};

// L  #V×#V symmetric positive semi-definite stiffness matrix, fᵀLf = ∫|∇f|² for the piecewise
// linear f: L_ij = −½(cot α_ij + cot β_ij) for an edge ij, L_ii = −Σ_j L_ij (rows sum to zero).
// V #V×3 positions, F #F×3 faces.
Eigen::SparseMatrix<double> CotangentLaplacian(const Vertices& V, const Faces& F,
                                               const CotangentLaplacianOptions& options = {});

}  // namespace libmatch
