// Time per outer iteration and peak memory of the bijective matcher as the meshes grow.
// One size per process, so that the peak resident set belongs to that size:
//   build/bin/bench_matcher_scaling VERTICES [ITERATIONS [REORDER]]
// REORDER 0: the matcher works on the meshes in their remeshed numbering (MatcherOptions::
// reorder_meshes = false); default 1, the spatial renumbering.
// The pair: the bundled spot and its ExampleDeformation, both isotropically remeshed to about
// VERTICES vertices (independent triangulations), ground truth perturbed as the initial map.
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "libmatch/driver/matcher.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/projection/projector.h"
#include "libmatch/synthetic/deformed_pair.h"

// Seconds of CPU used by the whole process (all threads): on a shared machine, wall time
// includes waiting for a core, CPU time does not.
static double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv) {
  using namespace libmatch;
  using Clock = std::chrono::steady_clock;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_matcher_scaling VERTICES [ITERATIONS [REORDER]]\n");
    return 2;
  }
  const int wanted = std::atoi(argv[1]);
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 5;
  const bool reorder = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  // Equilateral triangles: #V ≈ #F/2 = A / (√3/2 · L²).
  const double edge = std::sqrt(spot.total_area() / (std::sqrt(3.0) / 2.0 * wanted));
  const auto t0 = Clock::now();
  const SyntheticPair pair = MakeDeformedRemeshedPair(spot, ExampleDeformation, edge, 1.05 * edge);
  const double setup = std::chrono::duration<double>(Clock::now() - t0).count();
  const Similarity s = UnitAreaSimilarity(pair.source), t = UnitAreaSimilarity(pair.target);
  const TriangleMesh source = pair.source.WithVertices(s.Apply(pair.source.V()));
  const TriangleMesh target = pair.target.WithVertices(t.Apply(pair.target.V()));

  MatcherOptions options;  // the configs/fast settings
  options.model = MatchModel::kBijective;
  options.beta = Schedule::Linear(1e3, 2e5, 30);
  options.eta = Schedule::Constant(0.001);
  options.max_iterations = iterations;
  options.solver.linear_solver = StepSolverOptions::LinearSolver::kConjugateGradients;
  options.solver.lm_max_iterations = 2;
  options.reorder_meshes = reorder;
  Matcher matcher(source, target, options);
  // Initial maps: the nearest-point projections of the unit-area meshes.
  matcher.Initialize(ProjectOnce(source.V(), target.V(), target.F()),
                     ProjectOnce(target.V(), source.V(), source.F()));
  double p = 0, y = 0, q = 0, yt = 0;
  const auto t1 = Clock::now();
  const double cpu1 = ProcessCpuSeconds();
  for (int k = 0; k < iterations; ++k) {
    const IterationRecord r = matcher.Iterate();
    p += r.seconds_p, y += r.seconds_y, q += r.seconds_q, yt += r.seconds_ytilde;
  }
  const double per_iteration =
      std::chrono::duration<double>(Clock::now() - t1).count() / iterations;
  const double cpu_per_iteration = (ProcessCpuSeconds() - cpu1) / iterations;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("| %d | %d | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f |\n",
              source.num_vertices(), target.num_vertices(), setup, per_iteration, cpu_per_iteration,
              p / iterations, y / iterations, q / iterations, yt / iterations,
              usage.ru_maxrss / 1024.0);
  return 0;
}
