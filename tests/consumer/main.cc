// Builds against the installed package; exits 0 only if the library computes the right area and
// the public shell energy (AddShellEnergy, the entry point for users' own ceres::Problem) is zero
// at rest and positive after a uniform scaling.
#include <ceres/problem.h>
#include <libmatch/energy/shell_elements.h>
#include <libmatch/mesh/generators.h>

#include <cmath>
#include <cstdio>

int main() {
  const libmatch::TriangleMesh grid = libmatch::MakeGrid(4, 3, 2.0, 1.0);
  std::printf("area %.6f\n", grid.total_area());
  if (!(std::abs(grid.total_area() - 2.0) < 1e-12)) return 1;

  const libmatch::TriangleMesh sphere = libmatch::MakeIcosphere(2);
  libmatch::Vertices y = sphere.V();  // row-major #V×3, the parameter blocks y + 3i
  ceres::Problem problem;
  libmatch::AddShellEnergy(&problem, sphere, libmatch::ElasticParams(), y.data());
  double at_rest = -1, scaled = -1;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &at_rest, nullptr, nullptr, nullptr);
  y *= 1.1;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &scaled, nullptr, nullptr, nullptr);
  std::printf("shell energy: %d residual blocks, cost %.3g at rest, %.6f scaled by 1.1\n",
              problem.NumResidualBlocks(), at_rest, scaled);
  return problem.NumResidualBlocks() > 0 && std::abs(at_rest) < 1e-18 && scaled > 1e-6 &&
                 std::isfinite(scaled)
             ? 0
             : 1;
}
