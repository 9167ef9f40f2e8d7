// One deformation step of the alternating scheme (DESIGN §3, paper §5.1) and its two solvers.
//
// The Y-step (P, Q, Ỹ fixed) minimises over Y (#V×3)
//   W_def(X, Y) + β ‖P X̃ − Y‖²_X + γ ‖Q Y − X̃‖²_X̃
// (γ = 0: the injective model (4); γ > 0: the Y-part of the bijective model (6)). The Ỹ-step is
// the same object with the roles of the two meshes swapped. The harmonic model
// (elastic.model = kHarmonic) puts α E_D (dirichlet.h) in place of W_def; optional terms: the fold
// penalty (fold_penalty.h), soft landmark anchors and curvature alignment (curvature_alignment.h).
//
// Solver paths (both minimise exactly the same function, see EvaluateStep):
//  kLbfgs — reference, as in the paper: a ceres::FirstOrderFunction that evaluates every element
//    with Jets in parallel over a fixed partition of the elements and sums deterministically (same
//    bits for any thread count), solved by ceres::GradientProblemSolver with L-BFGS and a Wolfe
//    line search.
//  kLevenbergMarquardt — fast: every term as residual blocks (membrane.h residual form, bending.h,
//    mismatch.h, reversibility.h) of a ceres::Problem with one 3-vector block per vertex, solved by
//    Levenberg–Marquardt (sparse Cholesky or CGNR). Warm-started from *Y.
// The admissible-edge mask (bending.h) is held fixed during each inner iteration of either solver
// and refreshed after it (paper §5.2), so the energy a solver sees is continuous within an
// iteration. SolveStep builds everything for one call; DeformationSolver (deformation_solver.h)
// keeps it across the steps of a run.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "libmatch/energy/elastic_params.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct DeformationStep {
  const TriangleMesh* rest = nullptr;  // X: rest shape (connectivity + rest data)
  ElasticParams elastic;
  double beta = 0.0;
  Vertices anchors;  // #V×3: P X̃ (mass weights: rest->vertex_mass())
  // #V×3 unit normals of the other surface at the anchors: needed (and read) only when
  // elastic.mismatch_tangential < 1 (mismatch.h).
  Eigen::MatrixX3d anchor_normals;
  double gamma = 0.0;                       // 0 → injective model, reverse term absent
  const SurfaceMap* reverse_map = nullptr;  // Q: one SurfacePoint per vertex of the other mesh,
                                            //    faces of rest->F()
  Vertices reverse_targets;                 // #Ṽ×3: X̃ (what Q Y should equal)
  Eigen::VectorXd reverse_mass;             // #Ṽ: lumped mass of the other mesh (M_X̃)
  // Fold penalty (elastic.fold_weight > 0): the other surface's unit normal where each rest
  // triangle is mapped (#F×3, eval/distortion.h MappedTriangleNormals).
  Eigen::MatrixX3d fold_normals;
  // Soft landmark anchors: landmark_weight · Σ_k |y_{v_k} − a_k|² (mismatch.h residuals).
  std::vector<int> landmark_vertices;  // #L vertices of rest
  Vertices landmark_positions;         // #L×3 anchors a_k (the landmarks on the other surface)
  double landmark_weight = 0.0;
  // Curvature alignment (curvature_alignment.h; beyond the paper), on when
  // curvature_alignment_weight κ > 0: per vertex i whose row g_i of curvature_gradients is
  // nonzero, κ m_i |g_i|² (ĝ_i·(y_i − a_i) − s_i)² with ĝ_i = g_i/|g_i|, a_i = anchors.row(i) (so
  // anchors are needed) and s_i = curvature_slides(i); m_i: rest->vertex_mass().
  double curvature_alignment_weight = 0.0;
  // #V×3: g_i, the gradient of the other surface's feature H̃ on the face of a_i (a tangent vector
  // of that face; a zero row: no term for vertex i).
  Eigen::MatrixX3d curvature_gradients;
  // #V: s_i, the slide along ĝ_i that would match the features by the linear model of H̃ at a_i,
  // −(H̃(a_i) − H_i)/|g_i|, clamped by the caller to where that model holds.
  Eigen::VectorXd curvature_slides;

  // Throws InputError naming the first inconsistency (null rest, bad parameters, wrong array
  // sizes, a reverse row whose face is out of range or whose barycentrics are invalid, NaN).
  // anchors may be empty when beta = 0; the reverse data may be absent when gamma = 0.
  void Check() const;
};

struct StepEnergies {  // each term already multiplied by its weight; total = sum
  // membrane: α W_mem, or α E_D for the harmonic model; fold, landmarks, curvature_alignment: the
  // optional terms.
  double membrane = 0, bending = 0, mismatch = 0, reversibility = 0, fold = 0, landmarks = 0,
         curvature_alignment = 0, total = 0;
  int admissible_edges = 0;
};

// The step's energy at Y (#V×3). Throws InputError if step.Check() fails or Y has the wrong size.
StepEnergies EvaluateStep(const DeformationStep& step, const Vertices& Y);

enum class SolverPath { kLbfgs /* reference, paper */, kLevenbergMarquardt /* fast */ };

struct StepSolverOptions {
  SolverPath path = SolverPath::kLevenbergMarquardt;
  // Iteration cap. L-BFGS: 50 (paper §5.1). LM uses lm_max_iterations instead: each LM iteration
  // costs a sparse factorisation (or a CG solve), and warm-started from the previous outer
  // iteration one LM iteration already goes below 50 L-BFGS iterations; 3 gets most of what 10
  // would (BENCHMARKS.md, "energy").
  int max_iterations = 50;
  int lm_max_iterations = 3;
  // LM's initial trust-region radius (Ceres' default 1e4). Rejected trial steps count as
  // iterations, so a fresh, too large radius can spend a small budget on rejections; pass the
  // previous call's StepReport::trust_region_radius to resume where it ended (clamped to
  // [1e-6, 1e12]).
  double initial_trust_region_radius = 1e4;
  double gradient_tolerance = 1e-8;  // Ceres' (projected) max-norm gradient test, both paths
  // Stop when |Δf|/f < function_tolerance. 1e-9: far below the energy changes that move a map
  // (the outer loop's own stopping test is relative decrease ~1e-6), so it only cuts idle
  // iterations near convergence.
  double function_tolerance = 1e-9;
  int threads = 0;      // L-BFGS evaluation; 0 = all cores (util/parallel_for.h). LM: one
                        // thread (Ceres' parallel sums depend on the schedule)
  int lbfgs_rank = 20;  // L-BFGS memory (Ceres' default)
  // LM's linear solver: exact sparse Cholesky of JᵀJ (SPARSE_NORMAL_CHOLESKY, SuiteSparse), or
  // inexact steps by Jacobi-preconditioned conjugate gradients on the normal equations (CGNR),
  // capped at max_linear_iterations — cheaper per iteration, less decrease per iteration
  // (BENCHMARKS.md, "energy").
  enum class LinearSolver { kSparseCholesky, kConjugateGradients };
  LinearSolver linear_solver = LinearSolver::kSparseCholesky;
  int max_linear_iterations = 10;
};

struct StepReport {
  bool success = false;  // false → *Y unchanged (never NaN)
  std::string message;   // why it failed / Ceres' summary line
  int iterations = 0;
  StepEnergies initial, final;
  double seconds = 0;
  double trust_region_radius = 0;  // LM: the radius at the end (feed into the next call)
};

// Minimises the step's energy over *Y, starting from *Y. success = the solver produced a finite
// result whose energy is not above the initial one (L-BFGS reaching its iteration cap or a line
// search stalling at round-off counts as success; a Ceres FAILURE with no decrease does not).
// Throws InputError if step.Check() fails or *Y has the wrong size / non-finite entries.
StepReport SolveStep(const DeformationStep& step, const StepSolverOptions& options, Vertices* Y);

}  // namespace libmatch
