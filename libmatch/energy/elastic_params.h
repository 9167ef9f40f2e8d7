// Material parameters of the discrete-shell deformation energy W_def (paper eq. 2, 7, 8, 9).
#pragma once

namespace libmatch {

enum class BendingModel {
  kCosine,  // eq. 9: (cos θ̂ − cos θ)² l̂²/d̂ — periodic, robust to degenerate states (default)
  kDiscreteShells,  // eq. 8: (θ̂ − θ)² l̂²/d̂ with the signed dihedral angle (for comparison)
};

enum class DeformationModel {
  kElastic,   // W_def = α W_mem + η W_bnd, the paper's thin shell (default)
  kHarmonic,  // α E_D, the Dirichlet energy (dirichlet.h): the RHM-style baseline, no bending
};

struct ElasticParams {
  DeformationModel model = DeformationModel::kElastic;
  double alpha = 20.0;  // membrane weight: W_def = alpha W_mem + eta W_bnd (eq. 2)
  double eta = 0.01;    // bending weight
  double mu = 1.0;      // Lamé coefficients of the membrane density W (eq. 7)
  double lambda = 1.0;
  // Threshold on det G below which −log det G continues linearly (C¹) so that W stays finite for
  // collapsed triangles (paper §4). det G = (a/â)², so 1e-4 switches at an area ratio of 1 %, far
  // below what a sensible deformation reaches (there the barrier already costs ≈ 6.9 per unit rest
  // area at μ = λ = 1), while the slope (μ/2 + λ/4)/ε = 7.5e3 keeps the problem well conditioned.
  // Must lie in (0, 1/e) so that both parts of the sum-of-squares form stay non-negative
  // (DESIGN §4b); ElasticParams::Check enforces it.
  double epsilon = 1e-4;
  BendingModel bending = BendingModel::kCosine;
  // Optional fold penalty (fold_penalty.h; beyond the paper): weight 0 = off; margin = the signed
  // area ratio along the target normal below which a deformed triangle is penalised.
  double fold_weight = 0.0;
  double fold_margin = 0.1;
  // Tangential relaxation of the mismatch term (mismatch.h; beyond the paper): τ ∈ (0, 1], the
  // weight of the anchor offset along the other surface relative to the offset across it; 1 = the
  // paper's β‖PX̃ − Y‖². τ < 1 needs DeformationStep::anchor_normals.
  double mismatch_tangential = 1.0;

  // Throws InputError naming the offending field unless alpha, eta, fold_weight ≥ 0, mu, lambda ≥ 0
  // (not both 0), 0 < epsilon < 1/e, fold_margin ≤ 1 and 0 < mismatch_tangential ≤ 1, all finite.
  void Check() const;
};

}  // namespace libmatch
