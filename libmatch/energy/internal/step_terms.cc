#include "libmatch/energy/internal/step_terms.h"

#include "libmatch/util/error.h"

namespace libmatch::internal {

StepTerms::StepTerms(std::shared_ptr<const ShellElements> shared, const ElasticParams& elastic)
    : elements(std::move(shared)),
      num_vertices(elements->num_vertices),
      membrane(elements.get(), elastic),
      dirichlet(elements.get(), elastic),
      bending(elements.get(), elastic) {
  fold.elements = elements.get();
  fold.weight = elastic.fold_weight;
  fold.margin = elastic.fold_margin;
}

StepTerms::StepTerms(std::shared_ptr<const ShellElements> shared, const DeformationStep& step)
    : StepTerms(std::move(shared), step.elastic) {
  if (num_vertices != step.rest->num_vertices())
    throw InputError("element table has " + std::to_string(num_vertices) +
                     " vertices, the step's rest mesh " +
                     std::to_string(step.rest->num_vertices()));
  SetCoupling(step);
}

StepTerms::StepTerms(const DeformationStep& step)
    : StepTerms(std::make_shared<const ShellElements>(*step.rest), step) {}

void StepTerms::SetCoupling(const DeformationStep& step) {
  mismatch.weight.clear();
  mismatch.anchors.resize(0, 3);
  if (step.beta > 0.0) {
    mismatch.weight.resize(num_vertices);
    const Eigen::VectorXd& mass = step.rest->vertex_mass();
    for (int i = 0; i < num_vertices; ++i) mismatch.weight[i] = step.beta * mass(i);
    mismatch.anchors = step.anchors;
    mismatch.tangential = step.elastic.mismatch_tangential;
    mismatch.normals = mismatch.tangential < 1.0 ? step.anchor_normals : Eigen::MatrixX3d();
  }
  reversibility.rows.clear();
  if (step.gamma > 0.0) {
    const Faces& F = step.rest->F();
    const SurfaceMap& Q = *step.reverse_map;
    reversibility.rows.reserve(Q.size());
    for (int j = 0; j < Q.size(); ++j) {
      const int f = Q[j].face;
      reversibility.rows.push_back({{F(f, 0), F(f, 1), F(f, 2)},
                                    Q[j].bary,
                                    step.reverse_targets.row(j).transpose(),
                                    step.gamma * step.reverse_mass(j)});
    }
  }
  fold.normals.clear();
  if (step.elastic.fold_weight > 0.0)
    for (int f = 0; f < step.fold_normals.rows(); ++f)
      fold.normals.push_back(step.fold_normals.row(f).transpose());
  landmarks.landmark_vertices.clear();
  landmarks.positions.resize(0, 3);
  if (step.landmark_weight > 0.0) {
    landmarks.landmark_vertices = step.landmark_vertices;
    landmarks.positions = step.landmark_positions;
    landmarks.weight = step.landmark_weight;
  }
  curvature_alignment.rows.clear();
  if (step.curvature_alignment_weight > 0.0) {
    const Eigen::VectorXd& mass = step.rest->vertex_mass();
    for (int i = 0; i < num_vertices; ++i) {
      const Eigen::Vector3d g = step.curvature_gradients.row(i).transpose();
      const double norm = g.norm();
      if (!(norm > 0.0)) continue;  // H̃ constant on the anchor's face: no direction
      curvature_alignment.rows.push_back({i, step.anchors.row(i).transpose(), g / norm,
                                          step.curvature_slides(i),
                                          step.curvature_alignment_weight * mass(i) * norm * norm});
    }
  }
}

StepEnergies EvaluateTerms(const StepTerms& terms, const double* y) {
  StepEnergies out;
  terms.ForEach([&](const auto& family) {
    out.*family.kEnergy +=
        FamilyEnergy(WithMask(family, nullptr), y);  // membrane and dirichlet share a slot
  });
  out.total = out.membrane + out.bending + out.mismatch + out.reversibility + out.fold +
              out.landmarks + out.curvature_alignment;
  for (char admissible : AdmissibleHinges(*terms.elements, y)) out.admissible_edges += admissible;
  return out;
}

void AddResidualBlocks(const StepTerms& terms, double* y, const std::vector<char>* mask,
                       ceres::Problem* problem, BlockStorage* storage) {
  terms.ForEach(
      [&](const auto& family) { AddFamilyBlocks(WithMask(family, mask), y, problem, storage); });
}

}  // namespace libmatch::internal
