#include "libmatch/energy/deformation_step.h"

#include <cmath>
#include <string>

#include "libmatch/energy/internal/step_terms.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void RequireFinite(const Eigen::Ref<const Eigen::MatrixXd>& A, const std::string& name) {
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < A.cols(); ++j)
      if (!std::isfinite(A(i, j)))
        throw InputError(name + " has a non-finite entry in row " + std::to_string(i));
}

}  // namespace

namespace internal {

void RequireShape(const Vertices& Y, int rows, const std::string& name) {
  if (Y.rows() != rows)
    throw InputError(name + " has " + std::to_string(Y.rows()) + " rows, expected " +
                     std::to_string(rows));
  RequireFinite(Y, name);
}

}  // namespace internal

using internal::RequireShape;

void DeformationStep::Check() const {
  if (rest == nullptr) throw InputError("DeformationStep.rest is null");
  elastic.Check();
  const int n = rest->num_vertices();
  if (!std::isfinite(beta) || beta < 0.0)
    throw InputError("DeformationStep.beta must be finite and >= 0, got " + std::to_string(beta));
  if (!std::isfinite(gamma) || gamma < 0.0)
    throw InputError("DeformationStep.gamma must be finite and >= 0, got " + std::to_string(gamma));
  if (!std::isfinite(curvature_alignment_weight) || curvature_alignment_weight < 0.0)
    throw InputError("DeformationStep.curvature_alignment_weight must be finite and >= 0, got " +
                     std::to_string(curvature_alignment_weight));
  if (beta > 0.0 || curvature_alignment_weight > 0.0)
    RequireShape(anchors, n, "DeformationStep.anchors");
  if (beta > 0.0 && elastic.mismatch_tangential < 1.0) {
    if (anchor_normals.rows() != n)
      throw InputError("DeformationStep.anchor_normals has " +
                       std::to_string(anchor_normals.rows()) + " rows, expected " +
                       std::to_string(n) + " (one per vertex; mismatch_tangential < 1)");
    RequireFinite(anchor_normals, "DeformationStep.anchor_normals");
  }
  if (gamma > 0.0) {
    if (reverse_map == nullptr)
      throw InputError("DeformationStep.reverse_map is null but gamma > 0");
    const int m = reverse_map->size();
    RequireShape(reverse_targets, m, "DeformationStep.reverse_targets");
    if (reverse_mass.size() != m)
      throw InputError("DeformationStep.reverse_mass has " + std::to_string(reverse_mass.size()) +
                       " entries, expected " + std::to_string(m) + " (one per reverse_map row)");
    for (int j = 0; j < m; ++j)
      if (!std::isfinite(reverse_mass(j)) || reverse_mass(j) < 0.0)
        throw InputError("DeformationStep.reverse_mass(" + std::to_string(j) +
                         ") must be finite and >= 0");
    try {
      reverse_map->Check(rest->num_faces(), 1e-6);
    } catch (const InputError& e) {
      throw InputError(std::string("DeformationStep.reverse_map: ") + e.what());
    }
  }
  if (elastic.fold_weight > 0.0) {
    if (fold_normals.rows() != rest->num_faces())
      throw InputError("DeformationStep.fold_normals has " + std::to_string(fold_normals.rows()) +
                       " rows, expected " + std::to_string(rest->num_faces()) + " (one per face)");
    RequireFinite(fold_normals, "DeformationStep.fold_normals");
  }
  if (!std::isfinite(landmark_weight) || landmark_weight < 0.0)
    throw InputError("DeformationStep.landmark_weight must be finite and >= 0");
  if (landmark_weight > 0.0) {
    RequireShape(landmark_positions, static_cast<int>(landmark_vertices.size()),
                 "DeformationStep.landmark_positions");
    for (int v : landmark_vertices)
      if (v < 0 || v >= n)
        throw InputError("DeformationStep.landmark_vertices: vertex " + std::to_string(v) +
                         " is outside [0, " + std::to_string(n) + ")");
  }
  if (curvature_alignment_weight > 0.0) {
    RequireShape(curvature_gradients, n, "DeformationStep.curvature_gradients");
    if (curvature_slides.size() != n)
      throw InputError("DeformationStep.curvature_slides has " +
                       std::to_string(curvature_slides.size()) + " entries, expected " +
                       std::to_string(n) + " (one per vertex)");
    RequireFinite(curvature_slides, "DeformationStep.curvature_slides");
  }
}

StepEnergies EvaluateStep(const DeformationStep& step, const Vertices& Y) {
  step.Check();
  RequireShape(Y, step.rest->num_vertices(), "Y");
  const internal::StepTerms terms(step);
  return internal::EvaluateTerms(terms, Y.data());
}

}  // namespace libmatch
