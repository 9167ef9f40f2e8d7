// deform-handles [MESH] [--lift H] [--out FILE]: the "add our terms to your own ceres::Problem"
// example. It deforms a mesh with a few handle constraints using only libmatch's public headers
// and plain Ceres:
//   - AddShellEnergy (shell_elements.h): one MembraneResidual per triangle and one cosine bending
//     residual per interior edge, built from the rest positions;
//   - one MismatchResidual (mismatch.h) per handle vertex, with a large weight, pulling it to its
//     goal position;
//   - Levenberg–Marquardt on SPARSE_NORMAL_CHOLESKY.
// Handles: the 2% of vertices with the smallest x stay in place, the 2% with the largest x are
// lifted by H · (bounding-box diagonal) along z (default H = 0.25). Without MESH, a unit
// icosphere (642 vertices) is used: its right cap is sheared upwards while the left cap stays.
// Prints checkable numbers: handle error, largest relative edge-length change, energies.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "libmatch/energy/elastic_params.h"
#include "libmatch/energy/mismatch.h"
#include "libmatch/energy/shell_elements.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/inline_openmp_regions.h"

int main(int argc, char** argv) {
  using namespace libmatch;
  try {
    std::string mesh_path, out_path;
    double lift = 0.25;
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        std::puts(
            "usage: deform-handles [MESH] [--lift H] [--out FILE]  (see the source for details)");
        return kExitOk;
      } else if (arg == "--lift") {
        lift = args.NumberValue();
      } else if (arg == "--out") {
        out_path = args.Value();
      } else if (!arg.empty() && arg[0] == '-') {
        throw InputError("unknown option " + arg);
      } else {
        mesh_path = arg;
      }
    }
    const TriangleMesh rest = mesh_path.empty() ? MakeIcosphere(3) : LoadMesh(mesh_path).mesh;
    const Vertices& X = rest.V();
    const int n = rest.num_vertices();

    // Handles by x coordinate.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return X(a, 0) < X(b, 0); });
    const int count = std::max(1, n / 50);
    const double offset = lift * rest.bounding_box_diagonal();
    std::vector<std::pair<int, Eigen::Vector3d>> handles;
    for (int k = 0; k < count; ++k) handles.push_back({order[k], X.row(order[k]).transpose()});
    for (int k = 0; k < count; ++k) {
      const int v = order[n - 1 - k];
      handles.push_back({v, X.row(v).transpose() + Eigen::Vector3d(0, 0, offset)});
    }

    // The user's own problem: one 3-vector parameter block per vertex.
    ElasticParams params;  // μ = λ = 1, ε = 1e-4
    params.alpha = 1.0;
    params.eta = 1e-2;
    const double handle_weight = 1e4;
    Vertices Y = X;
    ceres::Problem problem;
    double* y = Y.data();
    AddShellEnergy(&problem, rest, params, y);  // α W_mem + η W_bnd (cosine bending)
    for (const auto& [v, goal] : handles)
      problem.AddResidualBlock(MismatchResidual::Create(goal, handle_weight), nullptr, y + 3 * v);

    ceres::Solver::Options options;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-9;
    options.num_threads = 2;
    ceres::Solver::Summary summary;
    {
      const InlineOpenMpRegions inline_regions;  // CHOLMOD's regions (inline_openmp_regions.h)
      ceres::Solve(options, &problem, &summary);
    }

    double handle_error = 0, strain = 0;
    for (const auto& [v, goal] : handles)
      handle_error = std::max(handle_error, (Y.row(v).transpose() - goal).norm());
    for (int e = 0; e < rest.num_edges(); ++e) {
      const int a = rest.edges()(e, 0), b = rest.edges()(e, 1);
      const double l = (X.row(a) - X.row(b)).norm();
      strain = std::max(strain, std::abs((Y.row(a) - Y.row(b)).norm() - l) / l);
    }
    std::printf("vertices %d faces %d handles %zu lift %.6g\n", n, rest.num_faces(), handles.size(),
                offset);
    std::printf("termination %s iterations %zu\n",
                ceres::TerminationTypeToString(summary.termination_type),
                summary.iterations.size() - 1);
    std::printf("initial_cost %.10g\nfinal_cost %.10g\n", summary.initial_cost, summary.final_cost);
    std::printf("max_handle_error %.6g\n", handle_error);
    std::printf("max_edge_strain %.6g\n", strain);
    std::printf("z_range %.6g %.6g\n", Y.col(2).minCoeff(), Y.col(2).maxCoeff());
    if (!out_path.empty()) WriteMesh(out_path, Y, rest.F());
    return summary.IsSolutionUsable() ? kExitOk : kExitSolveFailed;
  } catch (const InputError& e) {
    std::fprintf(stderr, "deform-handles: %s\n", e.what());
    return kExitBadInput;
  }
}
