#include "libmatch/init/spectral_descriptors.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "libmatch/mesh/vertex_ids.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// G  #eigs×#energies filter weights g_e(λ_k)/Σ_k g_e(λ_k); the zero eigenvalue(s) get weight 0.
Eigen::MatrixXd WaveKernelFilters(const Eigen::VectorXd& eigenvalues,
                                  const WaveKernelOptions& options) {
  const int k = static_cast<int>(eigenvalues.size());
  const int ne = options.num_energies;
  if (ne < 1) throw InputError("wave kernel: num_energies must be at least 1");
  // λ_0 is zero up to round-off; anything below a tiny fraction of λ_max is treated as zero.
  const double lmax = eigenvalues.maxCoeff();
  const double zero = 1e-8 * std::abs(lmax);
  Eigen::VectorXd loglam = Eigen::VectorXd::Constant(k, std::nan(""));
  double emin = INFINITY, emax = -INFINITY;
  for (int j = 0; j < k; ++j)
    if (eigenvalues(j) > zero) {
      loglam(j) = std::log(eigenvalues(j));
      emin = std::min(emin, loglam(j));
      emax = std::max(emax, loglam(j));
    }
  if (!(emax > emin))
    throw InputError("wave kernel: need at least two distinct non-zero eigenvalues");
  const double step = ne > 1 ? (emax - emin) / (ne - 1) : (emax - emin);
  const double sigma = options.sigma_factor * step;
  if (options.stride < 1) throw InputError("wave kernel: stride must be at least 1");
  const int kept = (ne + options.stride - 1) / options.stride;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(k, kept);
  for (int e = 0; e < kept; ++e) {
    const double energy = emin + e * options.stride * step;
    double total = 0.0;
    for (int j = 0; j < k; ++j) {
      if (std::isnan(loglam(j))) continue;
      const double d = energy - loglam(j);
      G(j, e) = std::exp(-d * d / (2 * sigma * sigma));
      total += G(j, e);
    }
    G.col(e) /= total;
  }
  return G;
}

}  // namespace

Eigen::MatrixXd WaveKernelSignature(const LaplaceSpectrum& spectrum,
                                    const WaveKernelOptions& options) {
  const Eigen::MatrixXd G = WaveKernelFilters(spectrum.eigenvalues, options);
  return spectrum.eigenvectors.cwiseAbs2() * G;
}

Eigen::MatrixXd WaveKernelMap(const LaplaceSpectrum& spectrum, const std::vector<int>& landmarks,
                              const WaveKernelOptions& options) {
  const Eigen::MatrixXd& Phi = spectrum.eigenvectors;
  CheckVertexIds(Eigen::Map<const Eigen::VectorXi>(landmarks.data(),
                                                   static_cast<Eigen::Index>(landmarks.size())),
                 Phi.rows(), "wave kernel map: landmark vertices");
  const Eigen::MatrixXd G = WaveKernelFilters(spectrum.eigenvalues, options);
  const int ne = static_cast<int>(G.cols());
  Eigen::MatrixXd out(Phi.rows(), ne * static_cast<int>(landmarks.size()));
  for (size_t l = 0; l < landmarks.size(); ++l) {
    const int v = landmarks[l];
    // Column e = Φ · diag(φ(l)) · G(:, e).
    const Eigen::MatrixXd weighted = Phi.row(v).transpose().asDiagonal() * G;
    out.middleCols(static_cast<Eigen::Index>(l) * ne, ne) = Phi * weighted;
  }
  return out;
}

void NormalizeDescriptors(const Eigen::VectorXd& mass, Eigen::MatrixXd* D) {
  for (int c = 0; c < D->cols(); ++c) {
    const double norm = std::sqrt(D->col(c).cwiseAbs2().dot(mass));
    if (norm > 0.0) D->col(c) /= norm;
  }
}

}  // namespace libmatch
