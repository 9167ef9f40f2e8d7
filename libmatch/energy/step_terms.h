// Internal: the precomputed elements of a deformation step, shared by EvaluateStep, the L-BFGS
// gradient function and the Levenberg–Marquardt problem builder. Not part of the stable API.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <ceres/problem.h>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/membrane.h"

namespace libmatch::internal {

struct ReverseRow {
  std::array<int, 3> vertices;  // face of the rest mesh the row lands on
  Eigen::Vector3d bary;
  Eigen::Vector3d target;       // x̃_j
  double weight;                // γ m̃_j
};

struct StepTerms {
  // W_def of `rest` only (no mismatch, no reversibility).
  StepTerms(const TriangleMesh& rest, const ElasticParams& elastic);
  // The whole step (call step.Check() first).
  explicit StepTerms(const DeformationStep& step);

  int num_vertices = 0;
  ElasticParams elastic;
  std::vector<std::array<int, 3>> triangles;
  std::vector<MembraneRest> membrane;
  std::vector<std::array<int, 4>> hinges;  // v0, v1, opp0, opp1
  std::vector<BendingRest> bending;
  std::vector<double> mismatch_weight;     // β m_i, empty when β = 0
  Vertices anchors;
  std::vector<ReverseRow> reverse;         // empty when γ = 0
};

// Term values at y (#V×3 row-major), each times its weight; sequential, double precision.
StepEnergies EvaluateTerms(const StepTerms& terms, const double* y);

// The admissible-edge mask at y: 1 per hinge whose two deformed triangles are non-degenerate.
std::vector<char> AdmissibleMask(const StepTerms& terms, const double* y);

// Adds every term as residual blocks on the per-vertex blocks y + 3 i (i < num_vertices). The
// bending residuals read their admissible flag from (*mask)[h], which must outlive the problem.
void AddResidualBlocks(const StepTerms& terms, double* y, const std::vector<char>* mask,
                       ceres::Problem* problem);

// Runs task(i) for i in [0, num_tasks) on `threads` threads (≤ 0: hardware concurrency).
void ParallelFor(int num_tasks, int threads, const std::function<void(int)>& task);

}  // namespace libmatch::internal
