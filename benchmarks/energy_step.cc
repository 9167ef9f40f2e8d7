// One Y-step on a 5K-vertex FAUST_r pair, both solver paths (prints a table; not Google Benchmark
// timing loops, since one run takes seconds).
//
//   build/bin/bench_energy_step [SOURCE.off TARGET.off] [--runs N]
//
// Default pair: ../shared/data/faust_r/off/tr_reg_000.off → tr_reg_010.off. Both meshes are
// scaled to unit area (DESIGN §2). Stand-in for the nearest-point projection (no projector in
// this module): P sends each vertex to the nearest target vertex (brute force), anchors = P X̃,
// and the step starts from Y0 = X (the two FAUST meshes are roughly aligned). (Y0 = P X̃ itself
// collapses 46% of the triangles, 17% to a point — a degenerate start, not a typical step.)
// Parameters of the first outer iteration of faust_intra (α = 20, η = 0.01, β = 1e3) and, for
// the bijective row, γ = 2e4 with Q the nearest source vertex of every target vertex.
//
// Protocol: L-BFGS with 50 iterations (the paper's inner solve) gives E_ref; LM runs with
// k = 1, 2, … iterations until its energy is ≤ E_ref; the table reports the median wall time of
// `runs` runs of each.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "libmatch/energy/deformation_step.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/surface_map.h"

using namespace libmatch;

namespace {

Eigen::VectorXi NearestVertices(const Vertices& from, const Vertices& to) {
  Eigen::VectorXi nearest(from.rows());
  for (int i = 0; i < from.rows(); ++i) {
    double best = 1e300;
    for (int j = 0; j < to.rows(); ++j) {
      const double d = (from.row(i) - to.row(j)).squaredNorm();
      if (d < best) best = d, nearest(i) = j;
    }
  }
  return nearest;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Run {
  double seconds, energy;
  int iterations;
  bool success;
};

Run Solve(const DeformationStep& step, const Vertices& y0, const StepSolverOptions& options,
          int runs) {
  std::vector<double> times;
  StepReport report;
  for (int r = 0; r < runs; ++r) {
    Vertices y = y0;
    report = SolveStep(step, options, &y);
    times.push_back(report.seconds);
  }
  if (getenv("VERBOSE")) std::printf("  %s\n", report.message.c_str());
  return {Median(times), report.final.total, report.iterations, report.success};
}

}  // namespace

int main(int argc, char** argv) {
  std::string source = LIBMATCH_SOURCE_DIR "/../shared/data/faust_r/off/tr_reg_000.off";
  std::string target = LIBMATCH_SOURCE_DIR "/../shared/data/faust_r/off/tr_reg_010.off";
  int runs = 3;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else
      positional.push_back(argv[i]);
  }
  if (positional.size() == 2) source = positional[0], target = positional[1];
  MeshData a, b;
  try {
    a = ReadMesh(source);
    b = ReadMesh(target);
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "bench_energy_step: %s (needs the shared FAUST_r data or two mesh paths)\n",
                 e.what());
    return 2;
  }
  const TriangleMesh x0(a.V, a.F), xt0(b.V, b.F);
  const TriangleMesh X(UnitAreaSimilarity(x0).Apply(x0.V()), x0.F());
  const TriangleMesh Xt(UnitAreaSimilarity(xt0).Apply(xt0.V()), xt0.F());
  const Eigen::VectorXi p = NearestVertices(X.V(), Xt.V());
  const Eigen::VectorXi q = NearestVertices(Xt.V(), X.V());
  const SurfaceMap P = SurfaceMap::FromVertexMap(p, Xt.F());
  const SurfaceMap Q = SurfaceMap::FromVertexMap(q, X.F());
  const Vertices anchors = P.Apply(Xt.V(), Xt.F());
  const Vertices Y0 = X.V();

  std::printf("source %s (%d vertices, %d faces), target %s (%d vertices)\n", source.c_str(),
              X.num_vertices(), X.num_faces(), target.c_str(), Xt.num_vertices());
  std::printf("%-10s %-26s %6s %10s %16s %8s\n", "model", "solver", "iters", "median s", "energy",
              "ok");
  for (bool bijective : {false, true}) {
    DeformationStep step;
    step.rest = &X;
    step.elastic.alpha = 20;
    step.elastic.eta = 0.01;
    step.beta = 1e3;
    step.anchors = anchors;
    if (bijective) {
      step.gamma = 2e4;
      step.reverse_map = &Q;
      step.reverse_targets = Xt.V();
      step.reverse_mass = Xt.vertex_mass();
    }
    const char* model = bijective ? "bijective" : "injective";
    const StepEnergies initial = EvaluateStep(step, Y0);
    std::printf("%-10s %-26s %6d %10s %16.10g %8s\n", model, "initial", 0, "-", initial.total, "-");

    StepSolverOptions lbfgs;
    lbfgs.path = SolverPath::kLbfgs;
    lbfgs.max_iterations = 50;
    lbfgs.function_tolerance = 0;  // exactly 50 iterations unless the gradient test fires
    const Run ref = Solve(step, Y0, lbfgs, runs);
    std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, "L-BFGS (50 it.)", ref.iterations,
                ref.seconds, ref.energy, ref.success);

    struct Variant {
      const char* name;
      StepSolverOptions::LinearSolver solver;
    };
    double best_speedup = 0;
    for (const Variant& v :
         {Variant{"LM Cholesky", StepSolverOptions::LinearSolver::kSparseCholesky},
          Variant{"LM CGNR(10)", StepSolverOptions::LinearSolver::kConjugateGradients}}) {
      StepSolverOptions lm;
      lm.path = SolverPath::kLevenbergMarquardt;
      lm.linear_solver = v.solver;
      lm.function_tolerance = 0;
      Run reach{0, 0, 0, false};
      int k = 1;
      for (; k <= 50; ++k) {
        lm.lm_max_iterations = k;
        reach = Solve(step, Y0, lm, 1);
        if (reach.energy <= ref.energy) break;
      }
      reach = Solve(step, Y0, lm, runs);
      const std::string label = std::string(v.name) + " to L-BFGS E";
      std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, label.c_str(), reach.iterations,
                  reach.seconds, reach.energy, reach.success);
      best_speedup = std::max(best_speedup, ref.seconds / reach.seconds);
      for (int iterations : {3, 10}) {
        lm.lm_max_iterations = iterations;
        const Run fixed = Solve(step, Y0, lm, runs);
        const std::string name = std::string(v.name) + ", " + std::to_string(iterations) + " it.";
        std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, name.c_str(), fixed.iterations,
                    fixed.seconds, fixed.energy, fixed.success);
      }
    }
    std::printf(
        "%-10s speed-up of the faster LM variant vs 50 L-BFGS iterations, equal energy: %.1fx\n",
        model, best_speedup);
    // The other direction: how long L-BFGS needs for the energy of 3 LM (Cholesky) iterations.
    StepSolverOptions lm3;
    lm3.lm_max_iterations = 3;
    lm3.function_tolerance = 0;
    const Run target = Solve(step, Y0, lm3, runs);
    Run slow{0, 0, 0, false};
    for (int cap = 100; cap <= 3200; cap *= 2) {
      lbfgs.max_iterations = cap;
      slow = Solve(step, Y0, lbfgs, 1);
      if (slow.energy <= target.energy) break;
    }
    std::printf(
        "%-10s %-26s %6d %10.3f %16.10g %8d  (target %.10g from LM Cholesky 3 it., %.3f s: "
        "%.1fx)\n",
        model, "L-BFGS to LM 3-it. E", slow.iterations, slow.seconds, slow.energy,
        slow.energy <= target.energy, target.energy, target.seconds, slow.seconds / target.seconds);

    // Warm start, as in later outer iterations: from the (nearly) converged Y of this step, the
    // next step with β raised by 5% (the default schedule adds ≈ 1e3 per iteration at β ≈ 2e4).
    {
      StepSolverOptions converge;
      converge.lm_max_iterations = 30;
      Vertices warm = Y0;
      SolveStep(step, converge, &warm);
      DeformationStep next = step;
      next.beta *= 1.05;
      const double e0 = EvaluateStep(next, warm).total;
      std::printf("%-10s %-26s %6d %10s %16.10g %8s\n", model, "warm: initial (beta+5%)", 0, "-",
                  e0, "-");
      StepSolverOptions w_lbfgs;
      w_lbfgs.path = SolverPath::kLbfgs;
      const Run wl = Solve(next, warm, w_lbfgs, runs);
      std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, "warm: L-BFGS (defaults)",
                  wl.iterations, wl.seconds, wl.energy, wl.success);
      for (int iterations : {1, 3}) {
        StepSolverOptions w_lm;
        w_lm.lm_max_iterations = iterations;
        const Run r = Solve(next, warm, w_lm, runs);
        const std::string name = "warm: LM Cholesky " + std::to_string(iterations) + " it.";
        std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, name.c_str(), r.iterations,
                    r.seconds, r.energy, r.success);
        w_lm.linear_solver = StepSolverOptions::LinearSolver::kConjugateGradients;
        const Run c = Solve(next, warm, w_lm, runs);
        const std::string cname = "warm: LM CGNR(10) " + std::to_string(iterations) + " it.";
        std::printf("%-10s %-26s %6d %10.3f %16.10g %8d\n", model, cname.c_str(), c.iterations,
                    c.seconds, c.energy, c.success);
      }
    }
  }
  return 0;
}
