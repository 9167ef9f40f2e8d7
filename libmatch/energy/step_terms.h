// Internal: the precomputed elements of a deformation step, shared by EvaluateStep, the L-BFGS
// gradient function and the Levenberg–Marquardt problem builder. Not part of the stable API.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <ceres/problem.h>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/fold_penalty.h"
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
  bool harmonic = false;                   // α E_D in place of W_def (no bending)
  std::vector<Eigen::Vector3d> fold_normals;  // per triangle; empty when the fold penalty is off
  std::vector<int> landmark_vertices;      // empty when there are no landmark anchors
  Vertices landmark_positions;
  double landmark_weight = 0.0;

  bool has_bending() const { return !harmonic && elastic.eta > 0.0; }
};

// The triangle's fold penalty residual (fold_penalty.h) at its corners y0, y1, y2.
template <typename T>
T FoldResidual(const StepTerms& terms, size_t t, const T* y0, const T* y1, const T* y2) {
  T r;
  FoldPenaltyResidual(terms.membrane[t].area, terms.fold_normals[t], terms.elastic.fold_margin,
                      terms.elastic.fold_weight)(y0, y1, y2, &r);
  return r;
}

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
