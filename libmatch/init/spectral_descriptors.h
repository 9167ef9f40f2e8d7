// Point descriptors computed from a Laplace spectrum: the wave kernel signature (Aubry et al.
// 2011) and its landmark-centred form, the wave kernel map, which breaks intrinsic symmetries.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/init/laplace_spectrum.h"

namespace libmatch {

struct WaveKernelOptions {
  int num_energies = 100;     // log-energies e_j evenly spaced over [log λ_1, log λ_max]
  double sigma_factor = 7.0;  // band width σ = sigma_factor · (spacing of the e_j)
  int stride = 1;  // evaluate only every stride-th energy (e_0, e_stride, …); σ is unchanged
};

// WKS(x, e) = Σ_k φ_k(x)² g_e(λ_k) / Σ_k g_e(λ_k), g_e(λ) = exp(−(e − log λ)² / 2σ²), over the
// non-zero eigenvalues of `spectrum`. Returns #V×⌈num_energies/stride⌉.
Eigen::MatrixXd WaveKernelSignature(const LaplaceSpectrum& spectrum,
                                    const WaveKernelOptions& options = {});

// Wave kernel map centred at vertex l: WKM_l(x, e) = Σ_k φ_k(x) φ_k(l) g_e(λ_k) / Σ_k g_e(λ_k).
// One block of ⌈num_energies/stride⌉ columns per landmark vertex.
Eigen::MatrixXd WaveKernelMap(const LaplaceSpectrum& spectrum, const std::vector<int>& landmarks,
                              const WaveKernelOptions& options = {});

// Scales every column d of D (#V×d) to unit mass-weighted norm √(Σ_i m_i d_i²) (zero columns
// are left as they are).
void NormalizeDescriptors(const Eigen::VectorXd& mass, Eigen::MatrixXd* D);

}  // namespace libmatch
