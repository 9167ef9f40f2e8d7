#include "libmatch/eval/geodesic_error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "libmatch/eval/exact_geodesics.h"
#include "libmatch/eval/heat_geodesics.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

// Points equal up to representation (the same vertex seen from different faces) share a key.
using PointKey = std::tuple<int, int, double, double, double>;
PointKey KeyOf(const SurfacePoint& p, const Faces& F) {
  const int vertex = VertexOfSurfacePoint(p, F);
  if (vertex >= 0) return {vertex, -1, 0.0, 0.0, 0.0};
  return {-1, p.face, p.bary(0), p.bary(1), p.bary(2)};
}

// Pair indices grouped by their distinct `to` point, in order of first appearance.
std::vector<std::vector<int>> GroupByTarget(const std::vector<SurfacePoint>& to, const Faces& F) {
  std::map<PointKey, int> group_of;
  std::vector<std::vector<int>> groups;
  for (int k = 0; k < static_cast<int>(to.size()); ++k) {
    const auto [it, inserted] = group_of.emplace(KeyOf(to[k], F), static_cast<int>(groups.size()));
    if (inserted) groups.emplace_back();
    groups[it->second].push_back(k);
  }
  return groups;
}

template <typename Solver>
void SolveGroup(Solver& solver, const std::vector<int>& group,
                const std::vector<SurfacePoint>& from, const std::vector<SurfacePoint>& to,
                Eigen::VectorXd& out) {
  std::vector<SurfacePoint> queries;
  queries.reserve(group.size());
  for (int k : group) queries.push_back(from[k]);
  const Eigen::VectorXd d = solver.Distances(to[group.front()], queries);
  for (size_t j = 0; j < group.size(); ++j) out(group[j]) = d(j);
}

// Solves every group with `threads` workers (0 = all cores), each owning its own solver (CGAL's
// solvers keep per-source state, so one instance cannot be shared). Groups write disjoint entries
// of `out`, so the result does not depend on the schedule.
template <typename Solver>
void SolveAllGroups(const TriangleMesh& mesh, const std::vector<std::vector<int>>& groups,
                    const std::vector<SurfacePoint>& from, const std::vector<SurfacePoint>& to,
                    int threads, Eigen::VectorXd& out) {
  const int workers =
      std::max(1, std::min<int>(ResolveThreads(threads), static_cast<int>(groups.size())));
  std::atomic<size_t> next{0};
  ParallelFor(workers, workers, [&](int) {
    Solver solver(mesh);
    for (size_t g = next++; g < groups.size(); g = next++) {
      try {
        SolveGroup(solver, groups[g], from, to, out);
      } catch (...) {
        next = groups.size();  // the other workers stop too; ParallelFor rethrows
        throw;
      }
    }
  });
}

// Exact distances for the pairs of one group whose current (heat) distance is ≤ max_radius,
// computed on the patch of faces that meet the Euclidean ball B(g, R) around the group's point g,
// R = min(max_radius, 1.5 × largest such distance). A geodesic of length ≤ R stays in B(g, R)
// (Euclidean ≤ geodesic), hence in the patch, so a patch distance ≤ R is the exact distance.
// Returns the number of pairs replaced.
int RefineGroupLocally(const TriangleMesh& mesh, const Eigen::VectorXd& longest_edge,
                       const std::vector<int>& group, const std::vector<SurfacePoint>& from,
                       const std::vector<SurfacePoint>& to, double max_radius,
                       Eigen::VectorXd& distances) {
  std::vector<int> candidates;
  double largest = 0.0;
  for (int k : group)
    if (distances(k) <= max_radius)
      candidates.push_back(k), largest = std::max(largest, distances(k));
  if (candidates.empty()) return 0;
  const double radius = std::min(max_radius, 1.5 * largest + 1e-12);
  const Vertices& V = mesh.V();
  const Faces& F = mesh.F();
  const Eigen::RowVector3d centre = to[group.front()].Evaluate(V, F);
  // A face whose corners are all farther than R + its longest edge cannot meet the ball.
  std::vector<int> patch_of_face(F.rows(), -1), patch_of_vertex(V.rows(), -1);
  std::vector<int> faces, vertices;
  for (int f = 0; f < F.rows(); ++f) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 3; ++j) nearest = std::min(nearest, (V.row(F(f, j)) - centre).norm());
    if (nearest > radius + longest_edge(f)) continue;
    patch_of_face[f] = static_cast<int>(faces.size());
    faces.push_back(f);
    for (int j = 0; j < 3; ++j)
      if (patch_of_vertex[F(f, j)] < 0) {
        patch_of_vertex[F(f, j)] = static_cast<int>(vertices.size());
        vertices.push_back(F(f, j));
      }
  }
  Vertices patch_V(vertices.size(), 3);
  for (size_t i = 0; i < vertices.size(); ++i) patch_V.row(i) = V.row(vertices[i]);
  Faces patch_F(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int j = 0; j < 3; ++j) patch_F(i, j) = patch_of_vertex[F(faces[i], j)];
  auto on_patch = [&](const SurfacePoint& p) {
    SurfacePoint q = p;
    q.face = patch_of_face[p.face];
    return q;
  };
  const SurfacePoint source = on_patch(to[group.front()]);
  if (source.face < 0) return 0;
  std::vector<int> inside;
  std::vector<SurfacePoint> queries;
  for (int k : candidates)
    if (patch_of_face[from[k].face] >= 0) inside.push_back(k), queries.push_back(on_patch(from[k]));
  if (queries.empty()) return 0;
  Eigen::VectorXd d;
  try {
    ExactGeodesics patch(patch_V, patch_F);
    d = patch.Distances(source, queries);
  } catch (const InputError&) {
    return 0;  // CGAL refused the patch (e.g. two fans touching at a vertex): keep the heat values
  }
  int replaced = 0;
  for (size_t j = 0; j < inside.size(); ++j)
    if (d(j) <= radius) distances(inside[j]) = d(j), ++replaced;
  return replaced;
}

}  // namespace

const char* GeodesicMethodName(GeodesicMethod method) {
  switch (method) {
    case GeodesicMethod::kExact:
      return "exact";
    case GeodesicMethod::kHeat:
      return "heat";
    case GeodesicMethod::kAuto:
      return "auto";
  }
  return "?";
}

GeodesicMethod ParseGeodesicMethod(const std::string& name) {
  if (name == "exact") return GeodesicMethod::kExact;
  if (name == "heat") return GeodesicMethod::kHeat;
  if (name == "auto") return GeodesicMethod::kAuto;
  throw InputError("unknown geodesic method '" + name + "' (expected exact, heat or auto)");
}

Eigen::VectorXd PairedGeodesicDistances(const TriangleMesh& mesh,
                                        const std::vector<SurfacePoint>& from,
                                        const std::vector<SurfacePoint>& to, GeodesicMethod method,
                                        int threads) {
  if (from.size() != to.size())
    throw InputError("paired geodesic distances: " + std::to_string(from.size()) +
                     " start points but " + std::to_string(to.size()) + " end points");
  SurfaceMap(from).Check(mesh.num_faces(), 1e-6);
  SurfaceMap(to).Check(mesh.num_faces(), 1e-6);
  Eigen::VectorXd out(from.size());
  const auto groups = GroupByTarget(to, mesh.F());
  if (method == GeodesicMethod::kExact) {
    SolveAllGroups<ExactGeodesics>(mesh, groups, from, to, threads, out);
  } else if (method == GeodesicMethod::kHeat) {
    SolveAllGroups<HeatGeodesics>(mesh, groups, from, to, threads, out);
  } else {
    throw InputError("paired geodesic distances: choose exact or heat, not auto");
  }
  return out;
}

GeodesicErrorResult ComputeGeodesicError(const TriangleMesh& target, const SurfaceMap& P,
                                         const GroundTruth& gt,
                                         const GeodesicErrorOptions& options) {
  gt.Check(P.size(), target.num_faces());
  P.Check(target.num_faces(), 1e-6);
  if (!(target.total_area() > 0.0)) throw InputError("geodesic error: target has zero area");
  const double normaliser = 1.0 / std::sqrt(target.total_area());

  GeodesicErrorResult result;
  result.source_vertices = gt.source_vertices;
  std::vector<SurfacePoint> mapped(gt.size());
  for (int k = 0; k < gt.size(); ++k) mapped[k] = P[gt.source_vertices(k)];

  // All distances of one evaluation share one solver: the ground truth and its mirror image are
  // solved as one list, so a point appearing in both is solved once.
  std::vector<SurfacePoint> from = mapped, to = gt.target_points;
  if (gt.has_symmetric()) {
    from.insert(from.end(), mapped.begin(), mapped.end());
    to.insert(to.end(), gt.symmetric_target_points.begin(), gt.symmetric_target_points.end());
  }
  const auto groups = GroupByTarget(to, target.F());
  GeodesicMethod method = options.method;
  if (method == GeodesicMethod::kAuto)
    method = static_cast<int>(groups.size()) <= options.max_exact_sources ? GeodesicMethod::kExact
                                                                          : GeodesicMethod::kHeat;
  result.method_used = method;

  Eigen::VectorXd distances(from.size());
  if (method == GeodesicMethod::kExact) {
    SolveAllGroups<ExactGeodesics>(target, groups, from, to, options.threads, distances);
  } else {
    SolveAllGroups<HeatGeodesics>(target, groups, from, to, options.threads, distances);
    if (options.local_exact_radius > 0.0) {
      Eigen::VectorXd longest_edge(target.num_faces());
      const Vertices& V = target.V();
      const Faces& F = target.F();
      for (int f = 0; f < F.rows(); ++f)
        longest_edge(f) = std::max({(V.row(F(f, 0)) - V.row(F(f, 1))).norm(),
                                    (V.row(F(f, 1)) - V.row(F(f, 2))).norm(),
                                    (V.row(F(f, 2)) - V.row(F(f, 0))).norm()});
      std::atomic<int> replaced{0};
      const double radius = options.local_exact_radius / normaliser;
      ParallelFor(static_cast<int>(groups.size()), options.threads, [&](int g) {
        replaced +=
            RefineGroupLocally(target, longest_edge, groups[g], from, to, radius, distances);
      });
      result.locally_exact_pairs = replaced;
    }
    const int samples = std::min<int>(options.deviation_samples, static_cast<int>(groups.size()));
    if (samples > 0) {
      HeatGeodesics heat(target);
      ExactGeodesics exact(target);
      const std::vector<SurfacePoint> vertices =
          SurfaceMap::FromVertexMap(
              Eigen::VectorXi::LinSpaced(target.num_vertices(), 0, target.num_vertices() - 1),
              target.F())
              .points();
      HeatDeviation& dev = result.heat_deviation;
      double sum = 0.0, field_sum = 0.0;
      long field_count = 0;
      for (int s = 0; s < samples; ++s) {
        const auto& group = groups[static_cast<size_t>(s) * groups.size() / samples];
        // The group's own pairs (reported values) against exact, then the raw heat field.
        std::vector<SurfacePoint> queries;
        for (int k : group) queries.push_back(from[k]);
        const Eigen::VectorXd e_pairs = exact.Distances(to[group.front()], queries);
        for (size_t j = 0; j < group.size(); ++j) {
          const double diff = std::abs(distances(group[j]) - e_pairs(j)) * normaliser;
          sum += diff;
          dev.max_abs = std::max(dev.max_abs, diff);
          ++dev.sampled_pairs;
        }
        const Eigen::VectorXd e = exact.Distances(to[group.front()], vertices);
        const Eigen::VectorXd h = heat.Distances(to[group.front()], vertices);
        for (int v = 0; v < e.size(); ++v) {
          const double diff = std::abs(h(v) - e(v)) * normaliser;
          field_sum += diff;
          dev.field_max_abs = std::max(dev.field_max_abs, diff);
          ++field_count;
        }
        ++dev.sampled_sources;
      }
      dev.mean_abs = dev.sampled_pairs > 0 ? sum / dev.sampled_pairs : 0.0;
      dev.field_mean_abs = field_count > 0 ? field_sum / field_count : 0.0;
    }
  }
  for (int k = 0; k < distances.size(); ++k)
    if (std::isnan(distances(k)))
      throw SolveError(std::string("geodesic error: the ") + GeodesicMethodName(method) +
                       " solver returned NaN for ground-truth pair " +
                       std::to_string(k % gt.size()) + " (degenerate target mesh?)");
  // The heat method can return tiny negative values next to the source.
  distances = distances.cwiseMax(0.0) * normaliser;

  result.errors = distances.head(gt.size());
  if (gt.has_symmetric()) {
    result.symmetric_errors = distances.tail(gt.size());
    result.mean_symmetric = gt.size() > 0 ? result.symmetric_errors.mean() : 0.0;
  }
  result.stats = SummarizeErrors(result.errors, options.curve_max, options.curve_samples);
  return result;
}

}  // namespace libmatch
