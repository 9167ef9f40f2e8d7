// P-step benchmark (issue 4): rows = source vertices, projected in R^6 onto the target with
// positions (X̃, Ỹ). FAUST_r tr_reg_000 → tr_reg_010 when the data folder is present, generated
// tori of the same size otherwise; plus the growth to ~50K vertices (subdivided FAUST, or tori).
//
//   build/bin/bench_projection --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The situation the matcher meets: Y = (nearest-point map)·X̃ plus a small perturbation, Ỹ =
// (nearest-point map back)·X plus a perturbation; "warm" passes the map of the previous iteration
// (a P-step on a differently perturbed Y), "cold" passes none.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "libmatch/eval/curvature_feature.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/mesh/subdivision.h"
#include "libmatch/projection/projector.h"

namespace libmatch {
namespace {

// $LIBMATCH_DATA if set (as for the tests), else ../shared/data beside the checkout.
const std::string kData = std::getenv("LIBMATCH_DATA") ? std::getenv("LIBMATCH_DATA")
                                                       : LIBMATCH_SOURCE_DIR "/../shared/data";

// The FAUST_r mesh, or nullopt when the data is absent.
std::optional<TriangleMesh> FaustMesh(const std::string& name) {
  const std::string path = kData + "/faust_r/off/" + name;
  if (!std::ifstream(path)) return std::nullopt;
  return LoadMesh(path).mesh;
}

Vertices Bumpy(const TriangleMesh& m, double amplitude, double frequency) {
  Vertices V = m.V();
  for (int i = 0; i < V.rows(); ++i)
    V.row(i) *= 1.0 + amplitude * std::sin(frequency * V(i, 0)) * std::cos(frequency * V(i, 1));
  return V;
}

struct Scene {
  std::string name;
  Vertices X, Xt, Y, Yt;  // source, target, deformed source, deformed target (normalised)
  Faces F, Ft;
  SurfaceMap previous;  // the P-step map of the "previous iteration"
  // The curvature feature channel as the matcher builds it (CurvatureFeature):
  // cotangent mean curvature at unit area, clamped at the 99th percentile of |H|, 5 rounds of
  // 1-ring averaging; h on the target (the projector's mesh), s on the source (the rows).
  Eigen::VectorXd h, s;
};

Eigen::VectorXd SmoothedCurvature(const Vertices& V, const Faces& F) {
  return CurvatureFeature(TriangleMesh(V, F), CurvatureEstimator::kCotangent, 0.99, 5);
}

std::optional<TriangleMesh> ShrecMesh(const std::string& id) {
  const std::string path = kData + "/shrec07/meshes/" + id + ".off";
  if (!std::ifstream(path)) return std::nullopt;
  return LoadMesh(path).mesh;
}

Vertices Perturbed(const Vertices& V, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  Vertices out = V;
  for (int i = 0; i < out.rows(); ++i)
    for (int k = 0; k < 3; ++k) out(i, k) += n(rng);
  return out;
}

// size: 0 = the 5K pair, 1 = ~20K, 2 = ~50K or more; 3 = SHREC'07 glasses 42 -> 43 (when the
// data is present; else the 5K pair).
const Scene& GetScene(int size) {
  static std::map<int, std::unique_ptr<Scene>> cache;
  auto& slot = cache[size];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& s = *slot;
  std::optional<TriangleMesh> source = FaustMesh("tr_reg_000.off");
  std::optional<TriangleMesh> target = FaustMesh("tr_reg_010.off");
  if (size == 3) {
    std::optional<TriangleMesh> glasses_source = ShrecMesh("42"), glasses_target = ShrecMesh("43");
    if (glasses_source && glasses_target) source = glasses_source, target = glasses_target;
    size = 0;
  }
  if (source && target) {
    for (int k = 0; k < size; ++k)
      source = MidpointSubdivide(*source), target = MidpointSubdivide(*target);
    s.X = source->V(), s.F = source->F(), s.Xt = target->V(), s.Ft = target->F();
    s.name = source->V().rows() == 4999 ? "faust" : "glasses";
  } else {
    const int n[] = {50, 100, 160};  // n × 2n vertices: 5000, 20000, 51200
    const TriangleMesh source = MakeTorus(n[size], 2 * n[size]);
    const TriangleMesh target = MakeTorus(n[size] + 1, 2 * n[size] - 1);
    s.X = Bumpy(source, 0.05, 4.0);
    s.F = source.F();
    s.Xt = Bumpy(target, 0.08, 3.0);
    s.Ft = target.F();
    s.name = "torus";
  }
  s.X = UnitAreaSimilarity(TriangleMesh(s.X, s.F)).Apply(s.X);
  s.Xt = UnitAreaSimilarity(TriangleMesh(s.Xt, s.Ft)).Apply(s.Xt);
  const double edge = std::sqrt(4.0 / std::sqrt(3.0) / s.Ft.rows());  // typical edge length
  const SurfaceMap P0 = ProjectOnce(s.X, s.Xt, s.Ft);
  const SurfaceMap Q0 = ProjectOnce(s.Xt, s.X, s.F);
  const Vertices Y0 = P0.Apply(s.Xt, s.Ft);
  s.Y = Perturbed(Y0, 0.3 * edge, 1);
  s.Yt = Perturbed(Q0.Apply(s.X, s.F), 0.3 * edge, 2);
  Projector projector(s.Ft, s.Xt);
  projector.SetSecondary(s.Yt);
  const Vertices Y_before = Perturbed(Y0, 0.3 * edge, 3);
  s.previous = projector.Project(Y_before, &s.X, 1e4, 2e4, nullptr, 0);
  s.h = SmoothedCurvature(s.Xt, s.Ft);
  s.s = SmoothedCurvature(s.X, s.F);
  return s;
}

// Args: size, threads, warm (0 = cold, 1 = previous iteration's map, 2 = "settled": the answer
// itself, as in late iterations where few rows move), log10(beta) × 10.
void BM_PStep(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  const int warm = static_cast<int>(state.range(2));
  const double beta = std::pow(10.0, state.range(3) / 10.0), gamma = 2e4;
  Projector projector(s.Ft, s.Xt);
  projector.SetSecondary(s.Yt);
  const SurfaceMap settled =
      warm == 2 ? projector.Project(s.Y, &s.X, beta, gamma, nullptr, 0) : SurfaceMap();
  const SurfaceMap* previous = warm == 0 ? nullptr : warm == 1 ? &s.previous : &settled;
  ProjectionStats stats;
  for (auto _ : state) {
    SurfaceMap map = projector.Project(s.Y, &s.X, beta, gamma, previous, threads, &stats);
    benchmark::DoNotOptimize(map);
  }
  const char* kind[] = {"cold", "warm", "settled"};
  state.SetLabel(s.name + " " + std::to_string(s.Xt.rows()) + "v " + kind[warm]);
  state.counters["rows"] = stats.rows;
  state.counters["tests/row"] = double(stats.candidates_tested) / stats.rows;
  state.counters["changed"] = stats.rows_changed_face;
}

// The P-step with the curvature feature channel, kappa = w·beta as in the matcher (w =
// energy.curvature_feature_weight; configs/fast/nonisometric.yaml ships 3e-6). Args: scene (0 =
// FAUST 5K, 3 = glasses), threads, warm (as BM_PStep), log10(beta) × 10, w × 1e7 (0: channel off).
// Warm: the scene's previous map (without the channel, as BM_PStep); settled: this call's answer.
void BM_PStepFeature(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  const int warm = static_cast<int>(state.range(2));
  const double beta = std::pow(10.0, state.range(3) / 10.0), gamma = 2e4;
  const FeatureTerm feature{&s.s, 1e-7 * static_cast<double>(state.range(4)) * beta};
  Projector projector(s.Ft, s.Xt);
  projector.SetSecondary(s.Yt);
  projector.SetFeature(s.h);
  const SurfaceMap settled =
      warm == 2 ? projector.Project(s.Y, &s.X, beta, gamma, nullptr, 0, nullptr, feature)
                : SurfaceMap();
  const SurfaceMap* previous = warm == 0 ? nullptr : warm == 1 ? &s.previous : &settled;
  ProjectionStats stats;
  for (auto _ : state) {
    SurfaceMap map = projector.Project(s.Y, &s.X, beta, gamma, previous, threads, &stats, feature);
    benchmark::DoNotOptimize(map);
  }
  const char* kind[] = {"cold", "warm", "settled"};
  state.SetLabel(s.name + " " + std::to_string(s.Xt.rows()) + "v " + kind[warm]);
  state.counters["tests/row"] = double(stats.candidates_tested) / stats.rows;
  state.counters["changed"] = stats.rows_changed_face;
}

// The injective model's projection (gamma = 0): plain closest points of Y in R^3.
void BM_PStepInjective(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  const bool warm = state.range(2) != 0;
  Projector projector(s.Ft, s.Xt);
  ProjectionStats stats;
  for (auto _ : state) {
    SurfaceMap map =
        projector.Project(s.Y, nullptr, 1e3, 0.0, warm ? &s.previous : nullptr, threads, &stats);
    benchmark::DoNotOptimize(map);
  }
  state.SetLabel(s.name + " " + std::to_string(s.Xt.rows()) + "v " + (warm ? "warm" : "cold"));
  state.counters["tests/row"] = double(stats.candidates_tested) / stats.rows;
}

// The oracle on the same problem; rows limited by range(1) (0 = all) to keep big sizes bearable.
void BM_PStepBruteForce(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const int rows = state.range(1) ? static_cast<int>(state.range(1)) : int(s.Y.rows());
  const double beta = std::pow(10.0, state.range(2) / 10.0), gamma = 2e4;
  const Vertices Y = s.Y.topRows(rows), X = s.X.topRows(rows);
  for (auto _ : state) {
    SurfaceMap map = ProjectBruteForce(s.Ft, s.Xt, &s.Yt, Y, &X, beta, gamma);
    benchmark::DoNotOptimize(map);
  }
  state.SetLabel(s.name + " " + std::to_string(s.Xt.rows()) + "v, " + std::to_string(rows) +
                 " rows");
}

// The per-outer-iteration cost of a new Ỹ: rebuilding the secondary tree.
void BM_SetSecondary(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  Projector projector(s.Ft, s.Xt);
  for (auto _ : state) projector.SetSecondary(s.Yt);
  state.SetLabel(s.name + " " + std::to_string(s.Xt.rows()) + "v");
}

// β = 1e3, 1e4, 2e5 (log10 × 10 = 30, 40, 53), γ = 2e4.
BENCHMARK(BM_PStep)
    ->ArgNames({"size", "threads", "warm", "log10beta_x10"})
    ->ArgsProduct({{0}, {1, 2}, {0, 1, 2}, {30, 40, 53}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PStep)
    ->ArgNames({"size", "threads", "warm", "log10beta_x10"})
    ->ArgsProduct({{1, 2}, {1, 2}, {0, 1}, {30, 53}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Lopsided weights: gamma = 2e4 with beta = 10 (gamma ≫ beta) or 1e6 (beta ≫ gamma).
BENCHMARK(BM_PStep)
    ->ArgNames({"size", "threads", "warm", "log10beta_x10"})
    ->ArgsProduct({{0}, {2}, {0, 1}, {10, 60}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PStepFeature)
    ->ArgNames({"scene", "threads", "warm", "log10beta_x10", "w_x1e7"})
    ->ArgsProduct({{0, 3}, {1}, {0, 1, 2}, {30, 53}, {0, 30, 100}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PStepInjective)
    ->ArgNames({"size", "threads", "warm"})
    ->ArgsProduct({{0, 2}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PStepBruteForce)
    ->ArgNames({"size", "rows", "log10beta_x10"})
    ->Args({0, 0, 30})
    ->Args({0, 0, 53})
    ->Args({1, 250, 30})
    ->Args({2, 100, 30})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SetSecondary)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace libmatch

BENCHMARK_MAIN();
