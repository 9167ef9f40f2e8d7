#include "libmatch/init/orientation_projection.h"

#include <algorithm>
#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// The leading K×K blocks of k×k operators stored flattened column-major as columns.
Eigen::MatrixXd LeadingBlocks(const Eigen::MatrixXd& flat, int k, int K) {
  Eigen::MatrixXd out(K * K, flat.cols());
  for (Eigen::Index i = 0; i < flat.cols(); ++i) {
    const Eigen::Map<const Eigen::MatrixXd> O(flat.col(i).data(), k, k);
    Eigen::Map<Eigen::MatrixXd>(out.col(i).data(), K, K) = O.topLeftCorner(K, K);
  }
  return out;
}

}  // namespace

OrientationProjection::OrientationProjection(const FunctionalMapInputs& A,
                                             const FunctionalMapInputs& B, double weight)
    : RA_(A.orientation_operators), RB_(B.orientation_operators), k_A_(A.k), k_B_(B.k) {
  if (!(weight > 0.0) || !std::isfinite(weight))
    throw InputError("orientation projection: the weight must be positive and finite");
  if (RA_.rows() != static_cast<Eigen::Index>(k_A_) * k_A_ ||
      RB_.rows() != static_cast<Eigen::Index>(k_B_) * k_B_ || RA_.cols() != RB_.cols() ||
      RA_.cols() == 0)
    throw InputError(
        "orientation projection: both inputs need orientation operators of the same descriptors");
  const double orientation_norm = RA_.squaredNorm() + RB_.squaredNorm();
  const double multiplication_norm = A.operators.squaredNorm() + B.operators.squaredNorm();
  weight_ = orientation_norm > 0.0 ? weight * multiplication_norm / orientation_norm : 0.0;
}

const Eigen::LLT<Eigen::MatrixXd>& OrientationProjection::Factorisation(int K) {
  auto it = factorisations_.find(K);
  if (it != factorisations_.end()) return it->second;
  const int n = K * K;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
  AddOperatorCommutativityHessian(LeadingBlocks(RA_, k_A_, K), LeadingBlocks(RB_, k_B_, K), K, K,
                                  weight_, &H);
  Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success)
    throw SolveError("orientation projection: the normal equations are not positive definite");
  return factorisations_.emplace(K, std::move(llt)).first->second;
}

void OrientationProjection::Apply(Eigen::MatrixXd* C_AB) {
  if (C_AB == nullptr || C_AB->rows() != C_AB->cols() || C_AB->rows() < 1)
    throw InputError("orientation projection: the functional map must be square");
  const int K = std::min<int>(static_cast<int>(C_AB->rows()), std::min(k_A_, k_B_));
  const Eigen::MatrixXd block = C_AB->topLeftCorner(K, K);
  const Eigen::VectorXd x =
      Factorisation(K).solve(Eigen::Map<const Eigen::VectorXd>(block.data(), K * K));
  if (!x.allFinite()) throw SolveError("orientation projection: non-finite solution");
  C_AB->topLeftCorner(K, K) = Eigen::Map<const Eigen::MatrixXd>(x.data(), K, K);
}

}  // namespace libmatch
