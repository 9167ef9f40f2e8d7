#include "libmatch/init/laplace_spectrum.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// y = (L − σM)⁻¹ x with a sparse LDLᵀ factorisation (the operator Spectra's shift-invert mode
// needs; Spectra's own wrapper would use SparseLU, which is slower for this SPD matrix).
class ShiftInvertLdlt {
 public:
  using Scalar = double;
  ShiftInvertLdlt(const Eigen::SparseMatrix<double>& L, const Eigen::SparseMatrix<double>& M)
      : L_(L), M_(M) {}
  Eigen::Index rows() const { return L_.rows(); }
  Eigen::Index cols() const { return L_.cols(); }
  void set_shift(double sigma) {
    const Eigen::SparseMatrix<double> A = L_ - sigma * M_;
    solver_.compute(A);
    if (solver_.info() != Eigen::Success)
      throw SolveError("Laplace spectrum: factorisation of L - sigma*M failed");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = solver_.solve(x);
  }

 private:
  const Eigen::SparseMatrix<double>& L_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

LaplaceSpectrum ComputeLaplaceSpectrum(const TriangleMesh& mesh, int k,
                                       const LaplaceSpectrumOptions& options) {
  const int n = mesh.num_vertices();
  if (k < 1 || k >= n)
    throw InputError("Laplace spectrum: asked for " + std::to_string(k) +
                     " eigenpairs of a mesh with " + std::to_string(n) +
                     " vertices (need 1 <= k < #V)");
  const Eigen::SparseMatrix<double> L = CotangentLaplacian(mesh.V(), mesh.F(), options.laplacian);
  Eigen::VectorXd mass = mesh.vertex_mass();
  const double floor = options.min_relative_mass * mass.mean();
  mass = mass.cwiseMax(floor);
  Eigen::SparseMatrix<double> M(n, n);
  M.reserve(Eigen::VectorXi::Constant(n, 1));
  for (int i = 0; i < n; ++i) M.insert(i, i) = mass(i);
  M.makeCompressed();

  // A shift below 0 makes L − σM positive definite (L is only semi-definite). Scaled with the
  // first non-trivial eigenvalue's order of magnitude, ~1/area.
  const double sigma = -1e-3 / mesh.total_area();
  ShiftInvertLdlt op(L, M);
  Spectra::SparseSymMatProd<double> mass_op(M);
  const int ncv = std::min(n, std::max(2 * k + 1, k + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertLdlt, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, mass_op, k, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw SolveError("Laplace spectrum: eigen-solver did not converge for k = " +
                     std::to_string(k) + " on a mesh with " + std::to_string(n) + " vertices");

  LaplaceSpectrum out;
  out.eigenvalues = solver.eigenvalues();
  out.eigenvectors = solver.eigenvectors();
  out.mass = mass;
  // Spectra returns B-normalised vectors; renormalise anyway so ΦᵀMΦ = I holds to round-off.
  for (int j = 0; j < k; ++j) {
    const double norm2 = out.eigenvectors.col(j).cwiseAbs2().dot(mass);
    out.eigenvectors.col(j) /= std::sqrt(norm2);
  }
  if (!out.eigenvalues.allFinite() || !out.eigenvectors.allFinite())
    throw SolveError("Laplace spectrum: non-finite eigenpairs");
  return out;
}

}  // namespace libmatch
