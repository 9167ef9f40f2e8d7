// The low end of the Laplace–Beltrami spectrum of a mesh: the generalised eigenproblem
// L φ = λ M φ with the cotangent stiffness L and the lumped mass M.
#pragma once

#include <Eigen/Core>

#include "libmatch/init/cotangent_laplacian.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct LaplaceSpectrum {
  Eigen::VectorXd eigenvalues;   // k, ascending, λ_0 ≈ 0
  Eigen::MatrixXd eigenvectors;  // #V×k, column j = φ_j, M-orthonormal (ΦᵀMΦ = I)
  Eigen::VectorXd mass;          // #V lumped mass used (diagonal of M)

  int size() const { return static_cast<int>(eigenvalues.size()); }
};

struct LaplaceSpectrumOptions {
  CotangentLaplacianOptions laplacian;
  // Vertex masses are floored at this fraction of the mean mass, so M stays positive definite on
  // meshes with zero-area corners.
  double min_relative_mass = 1e-8;
};

// The k smallest eigenpairs of mesh (k < #V), by shift-invert Lanczos (Spectra) around a small
// negative shift with a sparse LDLᵀ factorisation of L − σM. Eigenvalues scale as 1/area: call it
// on unit-area meshes to compare spectra. Throws SolveError if the iteration does not converge.
LaplaceSpectrum ComputeLaplaceSpectrum(const TriangleMesh& mesh, int k,
                                       const LaplaceSpectrumOptions& options = {});

}  // namespace libmatch
