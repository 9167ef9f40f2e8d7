// Internal (not installed): the term table of one deformation step — the mesh's shared element
// table plus the step's weights, anchors and reverse rows — and what is derived from it for
// EvaluateStep, the L-BFGS gradient function and the Levenberg–Marquardt problem.
#pragma once

#include <ceres/problem.h>

#include <memory>
#include <string>
#include <vector>

#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/internal/element_terms.h"

namespace libmatch::internal {

struct StepTerms {
  // W_def of the mesh of `elements` only (no mismatch, no reversibility).
  StepTerms(std::shared_ptr<const ShellElements> elements, const ElasticParams& elastic);
  // The whole step (call step.Check() first); `elements` must be those of *step.rest.
  StepTerms(std::shared_ptr<const ShellElements> elements, const DeformationStep& step);
  // The same, building the element table of *step.rest.
  explicit StepTerms(const DeformationStep& step);

  // Replaces β, the anchors, γ, the reverse rows, the fold normals, the landmark anchors and the
  // curvature alignment rows by those of `step` (same rest mesh).
  void SetCoupling(const DeformationStep& step);

  // Calls fn(family) for every term family, in the fixed order that defines sums and layouts.
  template <class Fn>
  void ForEach(Fn&& fn) const {
    fn(membrane);
    fn(dirichlet);
    fn(bending);
    fn(mismatch);
    fn(reversibility);
    fn(fold);
    fn(landmarks);
    fn(curvature_alignment);
  }

  std::shared_ptr<const ShellElements> elements;
  int num_vertices = 0;
  MembraneTerm membrane;    // elastic model
  DirichletTerm dirichlet;  // harmonic model, in place of membrane and bending
  BendingTerm bending;      // mask null; solvers apply theirs with WithMask
  MismatchTerm mismatch;
  ReversibilityTerm reversibility;
  FoldPenaltyTerm fold;                        // optional (elastic.fold_weight > 0)
  LandmarkTerm landmarks;                      // optional (landmark_weight > 0)
  CurvatureAlignmentTerm curvature_alignment;  // optional (curvature_alignment_weight > 0)
};

// Throws InputError unless Y has `rows` rows, all finite (`name` names it in the message).
void RequireShape(const Vertices& Y, int rows, const std::string& name);

// Term values at y (#V×3 row-major), each times its weight; sequential, double precision. The
// bending terms apply the geometric admissibility test at y (regardless of terms.bending.mask).
StepEnergies EvaluateTerms(const StepTerms& terms, const double* y);

// Adds every term as residual blocks on the per-vertex blocks y + 3 i (i < num_vertices). The
// bending residuals read their admissible flag from (*mask)[h], which must outlive the problem.
// storage: as for AddFamilyBlocks (element_terms.h).
void AddResidualBlocks(const StepTerms& terms, double* y, const std::vector<char>* mask,
                       ceres::Problem* problem, BlockStorage* storage = nullptr);

}  // namespace libmatch::internal
