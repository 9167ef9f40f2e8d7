#include "libmatch/shell_space/geodesic_path.h"

#include <ceres/ceres.h>

#include <string>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/init/rigid_alignment.h"
#include "libmatch/shell_space/shell_pair_terms.h"
#include "libmatch/util/error.h"
#include "libmatch/util/inline_openmp_regions.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

void CheckFrame(const Vertices& X, int num_vertices, const std::string& name) {
  if (X.rows() != num_vertices)
    throw InputError(name + " has " + std::to_string(X.rows()) + " vertices, the mesh " +
                     std::to_string(num_vertices));
  if (!X.allFinite()) throw InputError(name + " has a non-finite coordinate");
}

// One step's terms W_def(S_a, S_b)·(K+1) on the per-vertex blocks of frames a and b.
void AddStep(const TriangleMesh& mesh, const ElasticParams& elastic, double factor, double* a,
             double* b, ceres::Problem* problem) {
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int i = mesh.F()(f, 0), j = mesh.F()(f, 1), k = mesh.F()(f, 2);
    problem->AddResidualBlock(MembranePairResidual::Create(elastic, factor * elastic.alpha),
                              nullptr, a + 3 * i, a + 3 * j, a + 3 * k, b + 3 * i, b + 3 * j,
                              b + 3 * k);
  }
  if (elastic.eta == 0.0) return;
  for (const Hinge& h : mesh.hinges())
    problem->AddResidualBlock(BendingPairResidual::Create(elastic.bending, factor * elastic.eta),
                              nullptr, a + 3 * h.v0, a + 3 * h.v1, a + 3 * h.opp0, a + 3 * h.opp1,
                              b + 3 * h.v0, b + 3 * h.v1, b + 3 * h.opp0, b + 3 * h.opp1);
}

}  // namespace

std::vector<Vertices> LinearBlendPath(const Vertices& A, const Vertices& B, int interior_frames) {
  if (interior_frames < 0) throw InputError("the number of interior frames must be ≥ 0");
  if (A.rows() != B.rows()) throw InputError("linear blend: the two shells differ in vertex count");
  std::vector<Vertices> frames;
  frames.reserve(interior_frames + 2);
  for (int k = 0; k <= interior_frames + 1; ++k) {
    const double t = static_cast<double>(k) / (interior_frames + 1);
    frames.push_back(k == 0 ? A : k == interior_frames + 1 ? B : Vertices((1.0 - t) * A + t * B));
  }
  return frames;
}

double ShellPathEnergy(const TriangleMesh& mesh, const std::vector<Vertices>& frames,
                       const ElasticParams& elastic) {
  if (frames.size() < 2) throw InputError("a shell path needs at least two frames");
  for (size_t k = 0; k < frames.size(); ++k)
    CheckFrame(frames[k], mesh.num_vertices(), "frame " + std::to_string(k));
  double sum = 0.0;
  for (size_t k = 0; k + 1 < frames.size(); ++k)
    sum += DeformationEnergy(mesh.WithVertices(frames[k]), frames[k + 1], elastic).total;
  return static_cast<double>(frames.size() - 1) * sum;
}

ShellPath ComputeShellGeodesic(const TriangleMesh& input, const Vertices& input_B,
                               const ShellPathOptions& options) {
  options.elastic.Check();
  if (options.interior_frames < 1)
    throw InputError("interpolation needs at least one interior frame");
  if (options.max_iterations < 0) throw InputError("max_iterations must be ≥ 0");
  CheckFrame(input.V(), input.num_vertices(), "the first shell");
  CheckFrame(input_B, input.num_vertices(), "the second shell");
  for (int f = 0; f < input.num_faces(); ++f)
    if (!(input.face_areas()(f) > 0.0))
      throw InputError("the first shell's face " + std::to_string(f) + " has zero area");
  const Similarity to_unit = options.unit_area ? UnitAreaSimilarity(input) : Similarity{};
  const TriangleMesh mesh = input.WithVertices(to_unit.Apply(input.V()));
  const Vertices B = to_unit.Apply(input_B);

  const int K = options.interior_frames, n = mesh.num_vertices();
  ShellPath path;
  path.frames = LinearBlendPath(mesh.V(), B, K);
  const std::vector<Vertices> blend = path.frames;
  path.linear_blend_energy = ShellPathEnergy(mesh, blend, options.elastic);

  ceres::Problem problem;
  const double factor = K + 1;
  for (int k = 0; k <= K; ++k)
    AddStep(mesh, options.elastic, factor, path.frames[k].data(), path.frames[k + 1].data(),
            &problem);
  for (Vertices* end : {&path.frames.front(), &path.frames.back()})
    for (int i = 0; i < n; ++i)
      if (problem.HasParameterBlock(end->data() + 3 * i))
        problem.SetParameterBlockConstant(end->data() + 3 * i);

  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  if (options.max_linear_iterations > 0) {
    solver.linear_solver_type = ceres::CGNR;
    solver.preconditioner_type = ceres::JACOBI;
    solver.min_linear_solver_iterations = 0;
    solver.max_linear_solver_iterations = options.max_linear_iterations;
  }
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.num_threads = ResolveThreads(options.threads);
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  {
    const InlineOpenMpRegions inline_regions;  // CHOLMOD's regions (inline_openmp_regions.h)
    ceres::Solve(solver, &problem, &summary);
  }
  path.iterations = static_cast<int>(summary.iterations.size()) - 1;
  path.converged = summary.termination_type == ceres::CONVERGENCE;
  path.solver_message = summary.message;
  if (!summary.IsSolutionUsable())
    throw SolveError("shell geodesic: the solver did not produce a usable path (" +
                     summary.message + ")");
  for (const Vertices& frame : path.frames)
    if (!frame.allFinite())
      throw SolveError("shell geodesic: the solver produced a non-finite frame");

  // Fix the rigid freedom of the interior frames: align each to its linear-blend frame.
  for (int k = 1; k <= K; ++k)
    path.frames[k] =
        FitRigidTransform(path.frames[k], blend[k], mesh.vertex_mass()).Apply(path.frames[k]);
  path.energy = ShellPathEnergy(mesh, path.frames, options.elastic);
  for (int k = 1; k <= K; ++k) path.frames[k] = to_unit.Inverse(path.frames[k]);
  path.frames.front() = input.V();  // the ends exactly as given
  path.frames.back() = input_B;
  return path;
}

}  // namespace libmatch
