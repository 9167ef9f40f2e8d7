#include "libmatch/init/functional_map.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "libmatch/init/orientation_operators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Multiplication operators O_i = Φᵀ M diag(d_i) Φ (k×k, symmetric) of every descriptor column,
// stored flattened column-major as columns of a k²×d matrix (entry (p, m) at row p + k·m).
// O_i(p, m) = Σ_v φ_p(v) φ_m(v) · m_v d_i(v): the products of the k(k+1)/2 basis pairs times M·D
// give the upper triangles of all d operators at once (half the work of d separate k×k products),
// summed over blocks of vertices to keep the pair table small; mirrored below the diagonal.
Eigen::MatrixXd FlattenedMultiplicationOperators(const Eigen::MatrixXd& Phi,
                                                 const Eigen::VectorXd& mass,
                                                 const Eigen::MatrixXd& D) {
  const Eigen::Index k = Phi.cols(), n = Phi.rows(), num_pairs = k * (k + 1) / 2;
  constexpr Eigen::Index kBlock = 1024;  // vertices per block
  Eigen::MatrixXd upper = Eigen::MatrixXd::Zero(num_pairs, D.cols());
  Eigen::MatrixXd pairs(std::min(n, kBlock), num_pairs);
  for (Eigen::Index start = 0; start < n; start += kBlock) {
    const Eigen::Index rows = std::min(kBlock, n - start);
    Eigen::Index c = 0;
    for (Eigen::Index m = 0; m < k; ++m)
      for (Eigen::Index p = 0; p <= m; ++p, ++c)
        pairs.col(c).head(rows) =
            Phi.col(p).segment(start, rows).cwiseProduct(Phi.col(m).segment(start, rows));
    const Eigen::MatrixXd weighted =
        mass.segment(start, rows).asDiagonal() * D.middleRows(start, rows);
    upper.noalias() += pairs.topRows(rows).transpose() * weighted;
  }
  Eigen::MatrixXd out(k * k, D.cols());
  Eigen::Index c = 0;
  for (Eigen::Index m = 0; m < k; ++m)
    for (Eigen::Index p = 0; p <= m; ++p, ++c) {
      out.row(p + k * m) = upper.row(c);
      out.row(m + k * p) = upper.row(c);
    }
  return out;
}

// Adds w·(the Hessian of ½ Σ_i ‖C X_i − Y_i C‖²_F) to H (unknown vec(C), C(p, q) at p + k_B·q)
// for general (not symmetric) operators: X_i = column i of OA (k_A×k_A column-major), Y_i = column
// i of OB (k_B×k_B). The orientation operators are nearly antisymmetric, so the symmetric
// shortcut of the multiplication operators does not apply. The gradient is
// C X Xᵀ − Y C Xᵀ − Yᵀ C X + YᵀY C, whose entries at ((p,q),(m,l)) are δ_pm (X Xᵀ)(l,q) +
// δ_ql (YᵀY)(p,m) − X(q,l) Y(p,m) − X(l,q) Y(m,p).
void AddOperatorCommutativityHessian(const Eigen::MatrixXd& OA, const Eigen::MatrixXd& OB, int k_A,
                                     int k_B, double w, Eigen::MatrixXd* H) {
  auto idx = [k_B](int p, int q) { return p + k_B * q; };
  Eigen::MatrixXd sum_XXt = Eigen::MatrixXd::Zero(k_A, k_A);
  Eigen::MatrixXd sum_YtY = Eigen::MatrixXd::Zero(k_B, k_B);
  for (Eigen::Index i = 0; i < OA.cols(); ++i) {
    const Eigen::Map<const Eigen::MatrixXd> X(OA.col(i).data(), k_A, k_A);
    const Eigen::Map<const Eigen::MatrixXd> Y(OB.col(i).data(), k_B, k_B);
    sum_XXt.noalias() += X * X.transpose();
    sum_YtY.noalias() += Y.transpose() * Y;
  }
  // cross((p,m),(q,l)) = Σ_i Y_i(p,m) X_i(q,l).
  const Eigen::MatrixXd cross = OB * OA.transpose();
  for (int q = 0; q < k_A; ++q)
    for (int l = 0; l < k_A; ++l)
      for (int p = 0; p < k_B; ++p) (*H)(idx(p, q), idx(p, l)) += w * sum_XXt(l, q);
  for (int q = 0; q < k_A; ++q)
    for (int p = 0; p < k_B; ++p)
      for (int m = 0; m < k_B; ++m) (*H)(idx(p, q), idx(m, q)) += w * sum_YtY(p, m);
  for (int l = 0; l < k_A; ++l)
    for (int m = 0; m < k_B; ++m)
      for (int q = 0; q < k_A; ++q)
        for (int p = 0; p < k_B; ++p)
          (*H)(idx(p, q), idx(m, l)) -=
              w * (cross(p + k_B * m, q + k_A * l) + cross(m + k_B * p, l + k_A * q));
}

}  // namespace

void AddOrientationOperators(const Vertices& V, const Faces& F, const Eigen::MatrixXd& D,
                             FunctionalMapInputs* inputs) {
  if (inputs == nullptr || inputs->spectrum == nullptr)
    throw InputError("functional map: inputs not prepared");
  if (D.cols() != inputs->coefficients.cols())
    throw InputError("functional map: orientation operators need the inputs' " +
                     std::to_string(inputs->coefficients.cols()) + " descriptor columns, got " +
                     std::to_string(D.cols()));
  inputs->orientation_operators =
      FlattenedOrientationOperators(V, F, inputs->spectrum->eigenvectors.leftCols(inputs->k), D);
}

FunctionalMapInputs PrepareFunctionalMapInputs(const LaplaceSpectrum& spectrum,
                                               const Eigen::MatrixXd& D, int k) {
  if (k < 1 || k > spectrum.size())
    throw InputError("functional map: basis size " + std::to_string(k) + " exceeds the spectrum (" +
                     std::to_string(spectrum.size()) + " eigenpairs)");
  if (D.rows() != spectrum.eigenvectors.rows())
    throw InputError("functional map: descriptors have " + std::to_string(D.rows()) +
                     " rows, the mesh " + std::to_string(spectrum.eigenvectors.rows()) +
                     " vertices");
  FunctionalMapInputs in;
  in.spectrum = &spectrum;
  in.k = k;
  const Eigen::MatrixXd Phi = spectrum.eigenvectors.leftCols(k);
  const Eigen::MatrixXd MD = spectrum.mass.asDiagonal() * D;
  in.coefficients = Phi.transpose() * MD;
  in.operators = FlattenedMultiplicationOperators(Phi, spectrum.mass, D);
  return in;
}

Eigen::MatrixXd FitFunctionalMap(const LaplaceSpectrum& A, const LaplaceSpectrum& B,
                                 const Eigen::MatrixXd& D_A, const Eigen::MatrixXd& D_B, int k_A,
                                 int k_B, const FunctionalMapOptions& options) {
  if (D_A.cols() != D_B.cols())
    throw InputError("functional map: the meshes have different numbers of descriptors");
  return FitFunctionalMap(PrepareFunctionalMapInputs(A, D_A, k_A),
                          PrepareFunctionalMapInputs(B, D_B, k_B), options);
}

Eigen::MatrixXd FitFunctionalMap(const FunctionalMapInputs& in_A, const FunctionalMapInputs& in_B,
                                 const FunctionalMapOptions& options) {
  if (in_A.spectrum == nullptr || in_B.spectrum == nullptr)
    throw InputError("functional map: inputs not prepared");
  if (in_A.coefficients.cols() != in_B.coefficients.cols())
    throw InputError("functional map: the meshes have different numbers of descriptors");
  if (!(options.orientation_weight >= 0.0) || !std::isfinite(options.orientation_weight))
    throw InputError("functional map: orientation_weight must be finite and non-negative");
  const LaplaceSpectrum& A = *in_A.spectrum;
  const LaplaceSpectrum& B = *in_B.spectrum;
  const int k_A = in_A.k, k_B = in_B.k;
  const Eigen::MatrixXd& a = in_A.coefficients;  // k_A×d
  const Eigen::MatrixXd& b = in_B.coefficients;  // k_B×d
  // Unknown vec(C), C(p, q) at index p + k_B·q. H is the Hessian of the quadratic energy, rhs
  // minus its gradient at C = 0.
  const int n = k_A * k_B;
  auto idx = [k_B](int p, int q) { return p + k_B * q; };
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd rhs_matrix = options.descriptor_weight * b * a.transpose();  // k_B×k_A

  // Descriptor preservation: ∂/∂C ½‖Ca − b‖² = (Ca − b)aᵀ → H[(p,q),(p,l)] += (aaᵀ)(l,q).
  const Eigen::MatrixXd aat = a * a.transpose();
  // Commutativity: ∂/∂C ½‖CX − YC‖² = C X² − 2·(Y C X) + Y² C for symmetric X, Y.
  const Eigen::MatrixXd& OA = in_A.operators;
  const Eigen::MatrixXd& OB = in_B.operators;
  Eigen::MatrixXd sum_X2 = Eigen::MatrixXd::Zero(k_A, k_A);
  Eigen::MatrixXd sum_Y2 = Eigen::MatrixXd::Zero(k_B, k_B);
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const Eigen::Map<const Eigen::MatrixXd> X(OA.col(i).data(), k_A, k_A);
    const Eigen::Map<const Eigen::MatrixXd> Y(OB.col(i).data(), k_B, k_B);
    sum_X2.noalias() += X * X;
    sum_Y2.noalias() += Y * Y;
  }
  // cross((p,m),(q,l)) = Σ_i Y_i(p,m) X_i(q,l).
  const Eigen::MatrixXd cross = OB * OA.transpose();
  const double wd = options.descriptor_weight, wc = options.commutativity_weight;
  for (int q = 0; q < k_A; ++q)
    for (int l = 0; l < k_A; ++l) {
      const double diag_block = wd * aat(l, q) + wc * sum_X2(l, q);
      for (int p = 0; p < k_B; ++p) H(idx(p, q), idx(p, l)) += diag_block;
    }
  for (int q = 0; q < k_A; ++q)
    for (int p = 0; p < k_B; ++p)
      for (int m = 0; m < k_B; ++m) H(idx(p, q), idx(m, q)) += wc * sum_Y2(p, m);
  for (int l = 0; l < k_A; ++l)
    for (int m = 0; m < k_B; ++m)
      for (int q = 0; q < k_A; ++q)
        for (int p = 0; p < k_B; ++p)
          H(idx(p, q), idx(m, l)) -= 2.0 * wc * cross(p + k_B * m, q + k_A * l);

  // Laplacian commutativity: diagonal, normalised so the weight does not depend on the scale of
  // the eigenvalues.
  Eigen::MatrixXd ev_sqdiff(k_B, k_A);
  for (int q = 0; q < k_A; ++q)
    for (int p = 0; p < k_B; ++p) {
      const double d = A.eigenvalues(q) - B.eigenvalues(p);
      ev_sqdiff(p, q) = d * d;
    }
  const double ev_norm = ev_sqdiff.norm();
  if (ev_norm > 0.0) ev_sqdiff /= ev_norm;
  for (int q = 0; q < k_A; ++q)
    for (int p = 0; p < k_B; ++p)
      H(idx(p, q), idx(p, q)) += options.laplacian_weight * ev_sqdiff(p, q);

  // Orientation preservation, on the multiplication operators' scale (FunctionalMapOptions).
  if (options.orientation_weight > 0.0) {
    const Eigen::MatrixXd& RA = in_A.orientation_operators;
    const Eigen::MatrixXd& RB = in_B.orientation_operators;
    if (RA.rows() != k_A * k_A || RB.rows() != k_B * k_B || RA.cols() != a.cols() ||
        RB.cols() != a.cols())
      throw InputError(
          "functional map: orientation_weight > 0 needs orientation operators of every "
          "descriptor on both meshes (AddOrientationOperators)");
    const double orientation_norm = RA.squaredNorm() + RB.squaredNorm();
    const double multiplication_norm = OA.squaredNorm() + OB.squaredNorm();
    if (orientation_norm > 0.0 && multiplication_norm > 0.0)
      AddOperatorCommutativityHessian(
          RA, RB, k_A, k_B, options.orientation_weight * multiplication_norm / orientation_norm,
          &H);
  }

  // A tiny ridge keeps the system definite when descriptors leave directions undetermined.
  H.diagonal().array() += 1e-12 * std::max(1.0, H.diagonal().maxCoeff());
  const Eigen::VectorXd rhs = Eigen::Map<const Eigen::VectorXd>(rhs_matrix.data(), n);
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success)
    throw SolveError("functional map: normal equations are not positive definite");
  const Eigen::VectorXd c = llt.solve(rhs);
  if (!c.allFinite()) throw SolveError("functional map: non-finite solution");
  return Eigen::Map<const Eigen::MatrixXd>(c.data(), k_B, k_A);
}

}  // namespace libmatch
