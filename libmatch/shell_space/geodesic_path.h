// Time-discrete geodesics in shell space (Heeren, Rumpf, Wardetzky, Wirth 2012; the paper's §6
// interpolation): the path S_0 = A, S_1, …, S_{K+1} = B of shells with one connectivity that
// minimises the discrete path energy
//   E[S_0, …, S_{K+1}] = (K+1) Σ_{k=0..K} W_def(S_k, S_{k+1}),  W_def = α W_mem + η W_bnd,
// the matcher's thin-shell energy (paper eq. 2) with S_k as rest and S_{k+1} as deformed shell.
// One Ceres problem holds every interior frame's vertices; Levenberg–Marquardt starts from the
// linear blend. W_def is invariant under a rigid motion of either argument, so each interior
// frame is free to move rigidly; the result fixes that freedom by aligning every interior frame
// rigidly (weighted Kabsch) to its linear-blend frame, which changes no energy.
#pragma once

#include <string>
#include <vector>

#include "libmatch/energy/elastic_params.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct ShellPathOptions {
  ElasticParams elastic;     // α, η, μ, λ, ε, bending model
  int interior_frames = 6;   // K ≥ 1: frames between the two ends
  int max_iterations = 100;  // Levenberg–Marquardt iterations
  double function_tolerance = 1e-9;
  double gradient_tolerance = 1e-10;
  int threads = 1;  // Ceres threads (0 = all cores; ResolveThreads in util/parallel_for.h)
  // LM's linear solver: exact sparse Cholesky of JᵀJ, or (max_linear_iterations > 0) that many
  // Jacobi-preconditioned conjugate-gradient iterations (inexact steps, much cheaper per step).
  int max_linear_iterations = 0;
  // Solve at unit area: both shells scaled by the similarity that takes A to unit area (the
  // matcher's convention, paper §5.2, so α and η mean what they mean there); frames are returned
  // in input units, energies in unit-area units.
  bool unit_area = true;
};

struct ShellPath {
  std::vector<Vertices> frames;    // K + 2 frames (#V×3 each); frames.front() = A, back() = B
  double energy = 0;               // path energy E of `frames`
  double linear_blend_energy = 0;  // path energy of the linear blend (the starting point)
  int iterations = 0;              // LM iterations used
  bool converged = false;          // Ceres reported convergence (not the iteration limit)
  std::string solver_message;      // Ceres' termination message
};

// The K interior frames of the linear blend (1 − t) A + t B, t = k/(K+1), with A and B around
// them: K + 2 frames.
std::vector<Vertices> LinearBlendPath(const Vertices& A, const Vertices& B, int interior_frames);

// E of `frames` (≥ 2, each #V×3 on connectivity `mesh.F()`), evaluated with DeformationEnergy.
// Throws InputError on a size mismatch or a frame (other than the last) with a zero-area triangle.
double ShellPathEnergy(const TriangleMesh& mesh, const std::vector<Vertices>& frames,
                       const ElasticParams& elastic);

// The time-discrete geodesic from A = mesh.V() to B (#V×3, same connectivity). A and B are
// returned unchanged as the end frames. Throws InputError on bad sizes, non-finite input, bad
// parameters or a zero-area triangle of A; SolveError when the solver cannot start (e.g. a linear
// blend frame with a collapsed triangle) or ends without a usable solution.
ShellPath ComputeShellGeodesic(const TriangleMesh& mesh, const Vertices& B,
                               const ShellPathOptions& options = {});

}  // namespace libmatch
