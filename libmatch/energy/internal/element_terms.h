// Internal (not installed): the term families of a deformation step and the generic code that
// derives everything the solvers need from each family's one functor.
//
// A term family is a set of elements, each touching kVertices vertices of Y, with
//   static constexpr int kVertices;                 vertices per element
//   static constexpr int kResiduals;                residuals per element, ½‖r‖² = its energy
//   static constexpr double StepEnergies::*kEnergy; where its (weighted) value is reported
//   int size() const;                               number of elements (0 when inactive)
//   std::array<int, kVertices> vertices(int e) const;
//   Residual residual(int e) const;                 Ceres-style functor
//                                                   bool operator()(const T* y_0, …, T* r) const
// and optionally (the membrane) a scalar form used for values and gradients instead of ½‖r‖²:
//   static constexpr bool kScalarForm = true;
//   Energy energy(int e) const;                     bool operator()(const T* y /*3·kVertices*/, T*
//   E)
// From that, ElementEnergy gives value and gradient (Jets), AddFamilyBlocks the residual blocks.
// A new term is one more family here and one more entry in StepTerms::ForEach (step_terms.h).
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>

#include <algorithm>
#include <array>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/curvature_alignment.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/dirichlet.h"
#include "libmatch/energy/fold_penalty.h"
#include "libmatch/energy/membrane.h"
#include "libmatch/energy/mismatch.h"
#include "libmatch/energy/reversibility.h"
#include "libmatch/energy/shell_elements.h"

namespace libmatch::internal {

// α W_mem: one element per triangle.
struct MembraneTerm {
  static constexpr int kVertices = 3;
  static constexpr int kResiduals = MembraneResidual::kNumResiduals;
  static constexpr bool kScalarForm = true;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::membrane;

  MembraneTerm(const ShellElements* shell, const ElasticParams& elastic)
      : elements(shell), params(elastic) {}
  const ShellElements* elements;
  ElasticParams params;  // weight params.alpha
  int size() const {
    return params.alpha > 0.0 && params.model == DeformationModel::kElastic
               ? static_cast<int>(elements->triangles.size())
               : 0;
  }
  std::array<int, 3> vertices(int e) const { return elements->triangles[e]; }
  MembraneResidual residual(int e) const {
    return MembraneResidual(elements->membrane[e], params.mu, params.lambda, params.epsilon,
                            params.alpha);
  }
  MembraneEnergy energy(int e) const {
    return MembraneEnergy(elements->membrane[e], params.mu, params.lambda, params.epsilon,
                          params.alpha);
  }
};

// η W_bnd of `model`: one element per hinge. With a mask, hinge h reads its flag (*mask)[h].
struct BendingTerm {
  static constexpr int kVertices = 4;
  static constexpr int kResiduals = 1;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::bending;

  BendingTerm(const ShellElements* shell, const ElasticParams& elastic,
              const std::vector<char>* admissible = nullptr)
      : elements(shell),
        model(elastic.bending),
        weight(elastic.model == DeformationModel::kElastic ? elastic.eta : 0.0),  // none in E_D
        mask(admissible) {}
  const ShellElements* elements;
  BendingModel model;
  double weight;  // η
  const std::vector<char>* mask;
  int size() const { return weight > 0.0 ? static_cast<int>(elements->hinges.size()) : 0; }
  std::array<int, 4> vertices(int e) const { return elements->hinges[e]; }
  BendingResidual residual(int e) const {
    return BendingResidual(model, elements->bending[e], weight, mask ? &(*mask)[e] : nullptr);
  }
};

// β‖PX̃ − Y‖²_X: one element per vertex.
struct MismatchTerm {
  static constexpr int kVertices = 1;
  static constexpr int kResiduals = 3;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::mismatch;

  std::vector<double> weight;  // #V: β m_i (empty when β = 0)
  Vertices anchors;            // #V×3: P X̃
  Eigen::MatrixX3d normals;    // #V×3 unit normals at the anchors (tangential < 1 only)
  double tangential = 1.0;     // τ: weight of the tangential part (mismatch.h)
  int size() const { return static_cast<int>(weight.size()); }
  std::array<int, 1> vertices(int e) const { return {e}; }
  MismatchResidual residual(int e) const {
    if (tangential == 1.0) return MismatchResidual(anchors.row(e).transpose(), weight[e]);
    return MismatchResidual(anchors.row(e).transpose(), weight[e], normals.row(e).transpose(),
                            tangential);
  }
};

// γ‖QY − X̃‖²_X̃: one element per row of Q.
struct ReverseRow {
  std::array<int, 3> vertices;  // face of the rest mesh the row lands on
  Eigen::Vector3d bary;
  Eigen::Vector3d target;  // x̃_j
  double weight;           // γ m̃_j
};

struct ReversibilityTerm {
  static constexpr int kVertices = 3;
  static constexpr int kResiduals = 3;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::reversibility;

  std::vector<ReverseRow> rows;  // empty when γ = 0
  int size() const { return static_cast<int>(rows.size()); }
  std::array<int, 3> vertices(int e) const { return rows[e].vertices; }
  ReversibilityResidual residual(int e) const {
    return ReversibilityResidual(rows[e].bary, rows[e].target, rows[e].weight);
  }
};

// α E_D (dirichlet.h), the harmonic model's deformation energy: one element per triangle, in
// place of the membrane (and without bending) when elastic.model is kHarmonic.
struct DirichletTerm {
  static constexpr int kVertices = 3;
  static constexpr int kResiduals = DirichletResidual::kNumResiduals;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::membrane;

  DirichletTerm(const ShellElements* shell, const ElasticParams& elastic)
      : elements(shell),
        weight(elastic.model == DeformationModel::kHarmonic ? elastic.alpha : 0.0) {}
  const ShellElements* elements;
  double weight;  // α, or 0 for the elastic model
  int size() const { return weight > 0.0 ? static_cast<int>(elements->triangles.size()) : 0; }
  std::array<int, 3> vertices(int e) const { return elements->triangles[e]; }
  DirichletResidual residual(int e) const {
    return DirichletResidual(elements->membrane[e], weight);
  }
};

// The fold penalty (fold_penalty.h): one element per triangle when elastic.fold_weight > 0.
struct FoldPenaltyTerm {
  static constexpr int kVertices = 3;
  static constexpr int kResiduals = 1;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::fold;

  const ShellElements* elements = nullptr;
  double weight = 0.0, margin = 0.0;
  std::vector<Eigen::Vector3d> normals;  // #F: the other surface's normal where each triangle maps
  int size() const { return static_cast<int>(normals.size()); }
  std::array<int, 3> vertices(int e) const { return elements->triangles[e]; }
  FoldPenaltyResidual residual(int e) const {
    return FoldPenaltyResidual(elements->membrane[e].area, normals[e], margin, weight);
  }
};

// Soft landmark anchors: one MismatchResidual per landmark.
struct LandmarkTerm {
  static constexpr int kVertices = 1;
  static constexpr int kResiduals = 3;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::landmarks;

  std::vector<int> landmark_vertices;  // empty when off
  Vertices positions;                  // #L×3
  double weight = 0.0;
  int size() const { return static_cast<int>(landmark_vertices.size()); }
  std::array<int, 1> vertices(int e) const { return {landmark_vertices[e]}; }
  MismatchResidual residual(int e) const {
    return MismatchResidual(positions.row(e).transpose(), weight);
  }
};

// κ m_i |g_i|² (ĝ_i·(y_i − a_i) − s_i)² (curvature_alignment.h): one element per vertex with a
// nonzero feature gradient g_i.
struct AlignmentRow {
  int vertex;
  Eigen::Vector3d anchor;     // a_i
  Eigen::Vector3d direction;  // ĝ_i
  double slide;               // s_i
  double weight;              // κ m_i |g_i|²
};

struct CurvatureAlignmentTerm {
  static constexpr int kVertices = 1;
  static constexpr int kResiduals = 1;
  static constexpr bool kScalarForm = false;
  static constexpr double StepEnergies::*kEnergy = &StepEnergies::curvature_alignment;

  std::vector<AlignmentRow> rows;  // empty when off
  int size() const { return static_cast<int>(rows.size()); }
  std::array<int, 1> vertices(int e) const { return {rows[e].vertex}; }
  CurvatureAlignmentResidual residual(int e) const {
    const AlignmentRow& row = rows[e];
    return CurvatureAlignmentResidual(row.anchor, row.direction, row.slide, row.weight);
  }
};

// The family as it reads the admissible-edge mask `mask` (only bending reads one).
template <class Family>
const Family& WithMask(const Family& family, const std::vector<char>*) {
  return family;
}
inline BendingTerm WithMask(const BendingTerm& family, const std::vector<char>* mask) {
  BendingTerm masked = family;
  masked.mask = mask;
  return masked;
}

// ---- Generic derivations --------------------------------------------------------------------

template <class Functor, typename T, size_t... I>
bool CallOnBlocks(const Functor& f, const T* x, T* r, std::index_sequence<I...>) {
  return f((x + 3 * I)..., r);
}

// The energy of element e of `family` at its gathered coordinates x (3·kVertices values).
template <class Family, typename T>
bool ElementEnergyAt(const Family& family, int e, const T* x, T* energy) {
  if constexpr (Family::kScalarForm) {
    return family.energy(e)(x, energy);
  } else {
    T r[Family::kResiduals];
    if (!CallOnBlocks(family.residual(e), x, r, std::make_index_sequence<Family::kVertices>()))
      return false;
    T sum = r[0] * r[0];
    for (int i = 1; i < Family::kResiduals; ++i) sum += r[i] * r[i];
    *energy = 0.5 * sum;
    return true;
  }
}

// Energy of element e at y (#V×3 row-major) and, when gradient is not null, its 3·kVertices
// partial derivatives (vertex by vertex) by forward-mode autodiff. False if the functor fails.
template <class Family>
bool ElementEnergy(const Family& family, int e, const double* y, double* energy, double* gradient) {
  constexpr int n = 3 * Family::kVertices;
  const std::array<int, Family::kVertices> v = family.vertices(e);
  if (gradient == nullptr) {
    double x[n];
    for (int k = 0; k < Family::kVertices; ++k)
      for (int d = 0; d < 3; ++d) x[3 * k + d] = y[3 * v[k] + d];
    return ElementEnergyAt(family, e, x, energy);
  }
  using Jet = ceres::Jet<double, n>;
  Jet x[n];
  for (int k = 0; k < Family::kVertices; ++k)
    for (int d = 0; d < 3; ++d) x[3 * k + d] = Jet(y[3 * v[k] + d], 3 * k + d);
  Jet value;
  if (!ElementEnergyAt(family, e, x, &value)) return false;
  *energy = value.a;
  for (int i = 0; i < n; ++i) gradient[i] = value.v[i];
  return true;
}

// Sum of the family's element energies at y, in element order (sequential).
template <class Family>
double FamilyEnergy(const Family& family, const double* y) {
  double sum = 0.0;
  for (int e = 0; e < family.size(); ++e) {
    double value = 0.0;
    ElementEnergy(family, e, y, &value, nullptr);
    sum += value;
  }
  return sum;
}

template <size_t>
constexpr int kThree = 3;

template <class Family>
using ResidualOf = decltype(std::declval<const Family&>().residual(0));
template <class Family, size_t... I>
auto CostOfImpl(std::index_sequence<I...>)
    -> ceres::AutoDiffCostFunction<ResidualOf<Family>, Family::kResiduals, kThree<I>...>;
// The autodiff cost function of one element of `Family`: one 3-vector block per vertex.
template <class Family>
using CostOf = decltype(CostOfImpl<Family>(std::make_index_sequence<Family::kVertices>()));

template <class Family, size_t... I>
ceres::ResidualBlockId AddElementBlock(const Family& family, int e, ceres::CostFunction* cost,
                                       double* y, ceres::Problem* problem,
                                       std::index_sequence<I...>) {
  const std::array<int, Family::kVertices> v = family.vertices(e);
  return problem->AddResidualBlock(cost, nullptr, (y + 3 * v[I])...);
}

// Element e of `family` as a residual block on the per-vertex blocks y + 3i, with `cost` its
// cost function.
template <class Family>
ceres::ResidualBlockId AddElementBlock(const Family& family, int e, ceres::CostFunction* cost,
                                       double* y, ceres::Problem* problem) {
  return AddElementBlock(family, e, cost, y, problem,
                         std::make_index_sequence<Family::kVertices>());
}

template <class Family, size_t... I>
auto SizedCostOfImpl(std::index_sequence<I...>)
    -> ceres::SizedCostFunction<Family::kResiduals, kThree<I>...>;
template <class Family>
using SizedCostOf =
    decltype(SizedCostOfImpl<Family>(std::make_index_sequence<Family::kVertices>()));

// Whether a functor computes its residuals' Jacobian itself (MembraneResidual, BendingResidual):
//   bool EvaluateWithJacobian(const double* y_0, …, double* r, double** jacobians) const
// with the residuals bit for bit its operator()'s on Jets.
template <class Functor, class = void>
constexpr bool kHasOwnJacobian = false;
template <class Functor>
constexpr bool kHasOwnJacobian<Functor, std::void_t<decltype(&Functor::EvaluateWithJacobian)>> =
    true;

template <class Functor, size_t... I>
bool CallWithJacobian(const Functor& f, double const* const* x, double* r, double** jacobians,
                      std::index_sequence<I...>) {
  return f.EvaluateWithJacobian(x[I]..., r, jacobians);
}

// The cost function of one element of `Family` with its functor inline: autodiff as CostOf, or
// the functor's own Jacobian (kHasOwnJacobian). While *residuals_only is true it writes zero
// Jacobians and only the residuals, for a Jacobian Ceres requests but never reads (the one after
// the last allowed LM iteration, see DeformationSolver). Those residuals are bit for bit the
// autodiff path's: they are evaluated on one-derivative Jets, whose values follow the same
// arithmetic as any Jet's (plain doubles would not: a Jet divides by multiplying with the
// reciprocal).
template <class Family>
class ElementCost final : public SizedCostOf<Family> {
 public:
  using Residual = ResidualOf<Family>;
  ElementCost(const Residual& functor, const bool* residuals_only)
      : functor_(functor), residuals_only_(residuals_only) {}
  ElementCost(ElementCost&& other)  // std::vector needs it; the base is not copyable
      : functor_(other.functor_), residuals_only_(other.residuals_only_) {}
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    constexpr int kR = Family::kResiduals, kV = Family::kVertices;
    using Dims = typename SizedCostOf<Family>::ParameterDims;
    // Without residuals_only, as AutoDiffCostFunction (Ceres 2.1).
    if (jacobians == nullptr) return ceres::internal::VariadicEvaluate<Dims>(functor_, x, r);
    if (!*residuals_only_) {
      if constexpr (kHasOwnJacobian<Residual>)
        return CallWithJacobian(functor_, x, r, jacobians, std::make_index_sequence<kV>());
      return ceres::internal::AutoDifferentiate<kR, Dims>(functor_, x, kR, r, jacobians);
    }
    for (int k = 0; k < kV; ++k)
      if (jacobians[k] != nullptr) std::fill_n(jacobians[k], 3 * kR, 0.0);
    using ValueJet = ceres::Jet<double, 1>;
    ValueJet y[3 * kV], out[kR];
    for (int k = 0; k < kV; ++k)
      for (int d = 0; d < 3; ++d) y[3 * k + d] = ValueJet(x[k][d]);
    if (!CallOnBlocks(functor_, y, out, std::make_index_sequence<kV>())) return false;
    for (int i = 0; i < kR; ++i) r[i] = out[i].a;
    return true;
  }

 private:
  const Residual functor_;
  const bool* const residuals_only_;
};

// The cost functions of a problem that does not own them
// (Problem::Options::cost_function_ownership = DO_NOT_TAKE_OWNERSHIP): per family one array
// instead of two heap objects per block, and no per-block ownership bookkeeping in Ceres. It must
// outlive the problem. Its cost functions skip their Jacobians while *residuals_only is true.
struct BlockStorage {
  explicit BlockStorage(const bool* jacobians_unused) : residuals_only(jacobians_unused) {}
  const bool* residuals_only;
  std::vector<std::shared_ptr<void>> arrays;
};

// Every element of `family`, in element order. With `storage`, the problem must not own its cost
// functions and they are kept in *storage; without, the problem takes ownership of each.
template <class Family>
void AddFamilyBlocks(const Family& family, double* y, ceres::Problem* problem,
                     BlockStorage* storage = nullptr) {
  using Residual = ResidualOf<Family>;
  const int n = family.size();
  if (storage == nullptr) {
    for (int e = 0; e < n; ++e)
      AddElementBlock(family, e, new CostOf<Family>(new Residual(family.residual(e))), y, problem);
    return;
  }
  if (n == 0) return;
  auto costs = std::make_shared<std::vector<ElementCost<Family>>>();
  costs->reserve(n);  // no reallocation below: the problem points into the array
  for (int e = 0; e < n; ++e) {
    costs->emplace_back(family.residual(e), storage->residuals_only);
    AddElementBlock(family, e, &costs->back(), y, problem);
  }
  storage->arrays.push_back(std::move(costs));
}

}  // namespace libmatch::internal
