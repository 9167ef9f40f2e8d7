// Orientation-aware functional operators (Ren, Poulenard, Wonka, Ovsjanikov 2018, "Continuous and
// orientation-preserving correspondences via functional maps"): for a function f on a surface,
// O_f(u) = ⟨n × ∇f, ∇u⟩, the derivative of u along the level lines of f, turning anticlockwise
// about the outward normal n. An orientation-preserving map T (f = g∘T) carries O_g to O_f; a
// mirror reverses n × ∇ and carries O_g to −O_f. Intrinsic descriptors cannot tell the two
// apart, so the commutativity ‖C O^A_f − O^B_g C‖ of these operators is what penalises a mirrored
// functional map. Both meshes must be consistently oriented (outward normals).
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// The operators of every descriptor column of D (#V×d) in the basis Phi (#V×k, the first k
// Laplace eigenvectors of the mesh V, F): O_i = Φᵀ M D_i Φ (k×k), where D_i u takes u to the
// per-face values ⟨n_t × ∇d_i, ∇u⟩ (piecewise-linear gradients) and M spreads a face value to its
// corners with a third of the face area each (the lumped mass). Entry (p, m) is
// Σ_t area_t · mean_{corners of t}(φ_p) · ⟨n_t × ∇d_i, ∇φ_m⟩_t. Returned flattened column-major
// as the columns of a k²×d matrix (entry (p, m) of O_i at row p + k·m), the layout of
// FunctionalMapInputs::operators. Degenerate faces (zero area) contribute nothing. Throws
// InputError on mismatched sizes.
Eigen::MatrixXd FlattenedOrientationOperators(const Vertices& V, const Faces& F,
                                              const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& D);

}  // namespace libmatch
