// Functional map between two meshes (Ovsjanikov et al. 2012): the matrix C_AB (k_B×k_A) that takes
// the coefficients of a function on mesh A in A's Laplace basis to the coefficients of the
// corresponding function on mesh B, fitted by regularised linear least squares.
#pragma once

#include <Eigen/Core>

#include "libmatch/init/laplace_spectrum.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct FunctionalMapOptions {
  double descriptor_weight = 1.0;  // ½‖C a − b‖²_F, a = Φ_AᵀM_A D_A, b = Φ_BᵀM_B D_B
  double laplacian_weight = 1e-2;  // ½ Σ C_pq² (λ^A_q − λ^B_p)² / ‖(λ^A_q − λ^B_p)²‖_F
  double commutativity_weight = 1e-1;  // ½ Σ_i ‖C O^A_i − O^B_i C‖²_F, O_i = ΦᵀM diag(d_i) Φ
  // Orientation preservation (Ren et al. 2018; 0: off, the fit unchanged): ½ w/s² Σ_i
  // ‖C R^A_i − R^B_i C‖²_F with the orientation operators R_i = ΦᵀM D_i Φ, D_i u = ⟨n × ∇d_i, ∇u⟩
  // (orientation_operators.h), which change sign under a mirror. s² = Σ_i(‖R^A_i‖² + ‖R^B_i‖²) /
  // Σ_i(‖O^A_i‖² + ‖O^B_i‖²) puts them on the scale of the multiplication operators, so w compares
  // with commutativity_weight. w > 0 needs inputs prepared with orientation operators.
  double orientation_weight = 0.0;
};

// What the fit needs of one mesh: the descriptors' coefficients in the first k eigenvectors and
// the descriptors' multiplication operators. Computed once per mesh, used for both directions.
struct FunctionalMapInputs {
  const LaplaceSpectrum* spectrum = nullptr;
  int k = 0;
  Eigen::MatrixXd coefficients;  // k×d, Φᵀ M D
  Eigen::MatrixXd operators;  // k²×d, column i = O_i = Φᵀ M diag(d_i) Φ flattened column-major
  // k²×d orientation operators of the same columns (AddOrientationOperators), or empty.
  Eigen::MatrixXd orientation_operators;
};
// spectrum must outlive the result. D #V×d descriptor columns.
FunctionalMapInputs PrepareFunctionalMapInputs(const LaplaceSpectrum& spectrum,
                                               const Eigen::MatrixXd& D, int k);

// Adds the orientation operators of the descriptors D (the same columns as `inputs`) on the mesh
// V, F whose spectrum `inputs` was prepared from (V the positions that spectrum was computed on).
void AddOrientationOperators(const Vertices& V, const Faces& F, const Eigen::MatrixXd& D,
                             FunctionalMapInputs* inputs);

// C_AB (k_B×k_A) from prepared inputs with the same descriptor columns.
Eigen::MatrixXd FitFunctionalMap(const FunctionalMapInputs& A, const FunctionalMapInputs& B,
                                 const FunctionalMapOptions& options = {});

// Minimises the sum of the three quadratic terms above over C (k_B×k_A) exactly, with one dense
// Cholesky solve of size k_A·k_B. D_A #V_A×d and D_B #V_B×d are matching descriptor columns
// (same order), best normalised with NormalizeDescriptors. Uses the first k_A (k_B) eigenpairs.
Eigen::MatrixXd FitFunctionalMap(const LaplaceSpectrum& A, const LaplaceSpectrum& B,
                                 const Eigen::MatrixXd& D_A, const Eigen::MatrixXd& D_B, int k_A,
                                 int k_B, const FunctionalMapOptions& options = {});

}  // namespace libmatch
