// Orientation preservation during ZoomOut. ZoomOut's point-to-point steps see no orientation, so a
// map fitted with the orientation-preserving term (FunctionalMapOptions::orientation_weight) can
// turn parts of the surface over again while the basis grows. This correction replaces the
// leading K×K block of every induced functional map C (K = min(size of C, the fitted size)) by
// the nearest map that commutes with the orientation operators:
//   argmin_X ½‖X − C_K‖²_F + ½ (w/s²) Σ_i ‖X R^A_i − R^B_i X‖²_F,
// with s² the fit's normalisation (functional_map.h). The Hessian does not depend on C, so each
// block size is factorised once and every step is one back-substitution.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <map>

#include "libmatch/init/functional_map.h"

namespace libmatch {

class OrientationProjection {
 public:
  // A, B: inputs of the same descriptors with orientation operators (AddOrientationOperators);
  // weight > 0 and finite. Throws InputError otherwise.
  OrientationProjection(const FunctionalMapInputs& A, const FunctionalMapInputs& B, double weight);

  // C_AB square (k×k, k ≥ 1): its leading min(k, fitted size) block is replaced as above.
  void Apply(Eigen::MatrixXd* C_AB);

 private:
  const Eigen::LLT<Eigen::MatrixXd>& Factorisation(int K);

  Eigen::MatrixXd RA_, RB_;  // k_A²×d and k_B²×d orientation operators
  int k_A_, k_B_;
  double weight_;  // w/s²
  std::map<int, Eigen::LLT<Eigen::MatrixXd>> factorisations_;
};

}  // namespace libmatch
