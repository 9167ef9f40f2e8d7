// Per-element cost of the energy terms (value + derivatives) and of whole-mesh evaluation.
//   build/bin/bench_energy_elements [--benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true]
// items_per_second = elements per second (triangles or hinges); the per-element time is its
// inverse.
#include <benchmark/benchmark.h>
#include <ceres/ceres.h>

#include <random>
#include <vector>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/internal/step_gradient_function.h"
#include "libmatch/energy/membrane.h"
#include "libmatch/mesh/generators.h"

namespace {

using namespace libmatch;

// icosphere(5): 10242 vertices, 20480 triangles, 30720 hinges; Y a random perturbation.
struct Setup {
  Setup() : mesh(MakeIcosphere(5)) {
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 0.003);
    Y = mesh.V();
    for (int i = 0; i < Y.rows(); ++i)
      for (int k = 0; k < 3; ++k) Y(i, k) += n(rng);
    for (int f = 0; f < mesh.num_faces(); ++f)
      membrane.emplace_back(mesh.V().row(mesh.F()(f, 0)).transpose(),
                            mesh.V().row(mesh.F()(f, 1)).transpose(),
                            mesh.V().row(mesh.F()(f, 2)).transpose());
    for (const Hinge& h : mesh.hinges())
      bending.emplace_back(mesh.V().row(h.v0).transpose(), mesh.V().row(h.v1).transpose(),
                           mesh.V().row(h.opp0).transpose(), mesh.V().row(h.opp1).transpose());
  }
  TriangleMesh mesh;
  Vertices Y;
  std::vector<MembraneRest> membrane;
  std::vector<BendingRest> bending;
};

const Setup& Data() {
  static const Setup setup;
  return setup;
}

void BM_MembraneScalarValueGradient(benchmark::State& state) {
  const Setup& s = Data();
  const ElasticParams p;
  using Jet = ceres::Jet<double, 9>;
  double sink = 0;
  for (auto _ : state) {
    for (int f = 0; f < s.mesh.num_faces(); ++f) {
      Jet y[9];
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) y[3 * k + d] = Jet(s.Y(s.mesh.F()(f, k), d), 3 * k + d);
      Jet e;
      MembraneEnergy(s.membrane[f], p.mu, p.lambda, p.epsilon, 1.0)(y, &e);
      sink += e.a + e.v[0];
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * s.mesh.num_faces());
}
BENCHMARK(BM_MembraneScalarValueGradient)->Unit(benchmark::kMillisecond);

void BM_MembraneResidualJacobian(benchmark::State& state) {
  const Setup& s = Data();
  const ElasticParams p;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  for (const MembraneRest& r : s.membrane) costs.emplace_back(MembraneResidual::Create(r, p, 1.0));
  double residuals[4], j[3][12];
  double* jac[3] = {j[0], j[1], j[2]};
  for (auto _ : state) {
    for (int f = 0; f < s.mesh.num_faces(); ++f) {
      const double* blocks[3] = {&s.Y(s.mesh.F()(f, 0), 0), &s.Y(s.mesh.F()(f, 1), 0),
                                 &s.Y(s.mesh.F()(f, 2), 0)};
      costs[f]->Evaluate(blocks, residuals, jac);
    }
    benchmark::DoNotOptimize(residuals[0] + j[0][0]);
  }
  state.SetItemsProcessed(state.iterations() * s.mesh.num_faces());
}
BENCHMARK(BM_MembraneResidualJacobian)->Unit(benchmark::kMillisecond);

template <typename Residual>
void BM_BendingResidualJacobian(benchmark::State& state) {
  const Setup& s = Data();
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  for (const BendingRest& r : s.bending) costs.emplace_back(Residual::Create(r, 1.0));
  double residual, j[4][3];
  double* jac[4] = {j[0], j[1], j[2], j[3]};
  const auto& hinges = s.mesh.hinges();
  for (auto _ : state) {
    for (size_t h = 0; h < hinges.size(); ++h) {
      const double* blocks[4] = {&s.Y(hinges[h].v0, 0), &s.Y(hinges[h].v1, 0),
                                 &s.Y(hinges[h].opp0, 0), &s.Y(hinges[h].opp1, 0)};
      costs[h]->Evaluate(blocks, &residual, jac);
    }
    benchmark::DoNotOptimize(residual + j[0][0]);
  }
  state.SetItemsProcessed(state.iterations() * hinges.size());
}
BENCHMARK_TEMPLATE(BM_BendingResidualJacobian, CosineBendingResidual)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BendingResidualJacobian, DiscreteShellsBendingResidual)
    ->Unit(benchmark::kMillisecond);

// The L-BFGS path's whole evaluation (W_def + mismatch), threads = range(0); items = triangles +
// hinges.
void BM_StepGradientFunction(benchmark::State& state) {
  const Setup& s = Data();
  DeformationStep step;
  step.rest = &s.mesh;
  step.beta = 1e3;
  step.anchors = s.mesh.V();
  internal::StepGradientFunction function(step, static_cast<int>(state.range(0)));
  function.RefreshAdmissible(s.Y.data());
  std::vector<double> gradient(function.NumParameters());
  double cost;
  for (auto _ : state) {
    function.Evaluate(s.Y.data(), &cost, gradient.data());
    benchmark::DoNotOptimize(cost + gradient[0]);
  }
  state.SetItemsProcessed(state.iterations() * (s.mesh.num_faces() + s.mesh.hinges().size()));
}
BENCHMARK(BM_StepGradientFunction)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Building the LM path's ceres::Problem and one LM iteration (Cholesky), on the same mesh.
void BM_OneLevenbergMarquardtIteration(benchmark::State& state) {
  const Setup& s = Data();
  DeformationStep step;
  step.rest = &s.mesh;
  step.beta = 1e3;
  step.anchors = s.mesh.V();
  StepSolverOptions options;
  options.lm_max_iterations = 1;
  options.threads = 2;
  for (auto _ : state) {
    Vertices y = s.Y;
    const StepReport report = SolveStep(step, options, &y);
    benchmark::DoNotOptimize(report.final.total);
  }
}
BENCHMARK(BM_OneLevenbergMarquardtIteration)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
