#include "libmatch/eval/geodesic_error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "libmatch/eval/exact_geodesics.h"
#include "libmatch/eval/heat_geodesics.h"
#include "libmatch/mesh/vertex_faces.h"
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
  if (groups.empty()) return;  // no solver to build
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

// The shared data of the local exact passes.
struct LocalContext {
  const TriangleMesh& mesh;
  Eigen::VectorXd longest_edge;  // #F
  VertexFaces vertex_faces;
  explicit LocalContext(const TriangleMesh& m)
      : mesh(m), longest_edge(m.num_faces()), vertex_faces(m) {
    const Vertices& V = m.V();
    const Faces& F = m.F();
    for (int f = 0; f < F.rows(); ++f)
      longest_edge(f) = std::max({(V.row(F(f, 0)) - V.row(F(f, 1))).norm(),
                                  (V.row(F(f, 1)) - V.row(F(f, 2))).norm(),
                                  (V.row(F(f, 2)) - V.row(F(f, 0))).norm()});
  }
};

// Exact distances from the group's point g to the pairs `candidates` of the group, on the patch
// of faces that meet the region R(radius) and are connected to g's face through such faces
// (grown face by face through shared vertices). For a few candidates p_k the region is the union
// of the ellipsoids {x : |x − g| + |x − p_k| ≤ R}, otherwise the ball B(g, R), which holds them
// all. Every point x of a curve of length ≤ R from g to p_k lies in its ellipsoid (Euclidean ≤
// along the curve, on both sides of x), and the curve is connected, so it crosses patch faces
// only: a patch distance ≤ R is the exact distance. The ellipsoid of a pair at distance ≈ R is
// thin, so its patch has a fraction of the ball's faces. Writes those and returns the pairs
// written (others kept). patch_distances (optional, #candidates): every candidate's distance on
// the patch, ∞ when it is not on the patch; a path on the patch is a path on the mesh, so each is
// an upper bound.
int SolveOnPatch(const LocalContext& ctx, const std::vector<int>& candidates,
                 const SurfacePoint& centre_point, const std::vector<SurfacePoint>& from,
                 double radius, Eigen::VectorXd& distances, std::vector<char>* resolved = nullptr,
                 std::vector<double>* patch_distances = nullptr,
                 std::vector<char>* longer = nullptr) {
  if (patch_distances)
    patch_distances->assign(candidates.size(), std::numeric_limits<double>::infinity());
  const Vertices& V = ctx.mesh.V();
  const Faces& F = ctx.mesh.F();
  const Eigen::RowVector3d centre = centre_point.Evaluate(V, F);
  constexpr size_t kMaxEllipsoids = 8;
  std::vector<Eigen::RowVector3d> foci;  // the p_k, or none: the ball
  if (candidates.size() <= kMaxEllipsoids)
    for (int k : candidates) foci.push_back(from[k].Evaluate(V, F));
  // Every point of face f lies within its longest edge ℓ of each corner, so a face whose corners
  // all have |v − g| + |v − p| > R + 2ℓ (ball: |v − g| > R + ℓ) cannot meet the region.
  auto meets_region = [&](int f) {
    const double slack = ctx.longest_edge(f);
    double to_centre[3];
    for (int j = 0; j < 3; ++j) to_centre[j] = (V.row(F(f, j)) - centre).norm();
    if (foci.empty()) return std::min({to_centre[0], to_centre[1], to_centre[2]}) <= radius + slack;
    for (const Eigen::RowVector3d& p : foci)
      for (int j = 0; j < 3; ++j)
        if (to_centre[j] + (V.row(F(f, j)) - p).norm() <= radius + 2 * slack) return true;
    return false;
  };
  std::unordered_map<int, int> patch_of_face, patch_of_vertex;
  std::vector<int> faces{centre_point.face}, vertices;
  patch_of_face.emplace(centre_point.face, 0);
  for (size_t next = 0; next < faces.size(); ++next)
    for (int j = 0; j < 3; ++j) {
      const int v = F(faces[next], j);
      if (!patch_of_vertex.emplace(v, static_cast<int>(vertices.size())).second) continue;
      vertices.push_back(v);
      for (int k = ctx.vertex_faces.start[v]; k < ctx.vertex_faces.start[v + 1]; ++k) {
        const int f = ctx.vertex_faces.faces[k];
        if (patch_of_face.count(f) || !meets_region(f)) continue;
        patch_of_face.emplace(f, static_cast<int>(faces.size()));
        faces.push_back(f);
      }
    }
  Vertices patch_V(vertices.size(), 3);
  for (size_t i = 0; i < vertices.size(); ++i) patch_V.row(i) = V.row(vertices[i]);
  Faces patch_F(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int j = 0; j < 3; ++j) patch_F(i, j) = patch_of_vertex.at(F(faces[i], j));
  auto on_patch = [&](const SurfacePoint& p) {
    SurfacePoint q = p;
    q.face = patch_of_face.at(p.face);
    return q;
  };
  std::vector<int> inside;  // indices into candidates
  std::vector<SurfacePoint> queries;
  for (size_t c = 0; c < candidates.size(); ++c)
    if (patch_of_face.count(from[candidates[c]].face))
      inside.push_back(static_cast<int>(c)), queries.push_back(on_patch(from[candidates[c]]));
  if (queries.empty()) return 0;
  Eigen::VectorXd d;
  try {
    ExactGeodesics patch(patch_V, patch_F);
    d = patch.Distances(on_patch(centre_point), queries);
  } catch (const InputError&) {
    return 0;  // CGAL refused the patch (e.g. two fans touching at a vertex): keep the values
  }
  int written = 0;
  for (size_t j = 0; j < inside.size(); ++j) {
    const int k = candidates[inside[j]];
    if (patch_distances) (*patch_distances)[inside[j]] = d(j);
    if (d(j) <= radius) {
      distances(k) = d(j), ++written;
      if (resolved) (*resolved)[k] = 1;
    } else if (longer) {
      (*longer)[k] = 1;  // the patch holds every curve of length ≤ R to it: the geodesic is longer
    }
  }
  return written;
}

// Before any global solve: the pairs of a group that lie within max_radius (Euclidean) of its
// point, in two exact rounds (SolveOnPatch) whose regions follow the distances, not the mesh
// resolution (the cost of an exact solve grows faster than the patch's face count):
//  1. R = kFirstRound × their largest Euclidean distance: geodesics on a smooth surface are
//     rarely much longer than the chord, so this certifies most pairs on a thin patch;
//  2. for the pairs left, R = their patch distance from round 1 (an upper bound of the geodesic,
//     so the geodesic lies in the region and round 2 certifies it), or, for pairs round 1 did not
//     reach, twice their Euclidean distance plus the longest edge at the point.
// Both rounds are capped at max_radius. Marks the pairs written as resolved, and as `longer` the
// pairs whose geodesic is proven longer than max_radius (no local pass can certify them).
constexpr double kFirstRound = 1.25;
int ResolveGroupLocally(const LocalContext& ctx, const std::vector<int>& group,
                        const std::vector<SurfacePoint>& from, const std::vector<SurfacePoint>& to,
                        double max_radius, Eigen::VectorXd& distances, std::vector<char>& resolved,
                        std::vector<char>& longer) {
  const Vertices& V = ctx.mesh.V();
  const Faces& F = ctx.mesh.F();
  const SurfacePoint& point = to[group.front()];
  const Eigen::RowVector3d centre = point.Evaluate(V, F);
  const double edge = ctx.longest_edge(point.face);
  std::vector<int> candidates;
  std::vector<double> chord;
  for (int k : group) {
    const double e = (from[k].Evaluate(V, F) - centre).norm();
    if (e <= max_radius)
      candidates.push_back(k), chord.push_back(e);
    else
      longer[k] = 1;  // geodesic ≥ chord
  }
  if (candidates.empty()) return 0;
  const double largest = *std::max_element(chord.begin(), chord.end());
  std::vector<double> upper;
  int written = SolveOnPatch(ctx, candidates, point, from,
                             std::min(max_radius, kFirstRound * largest + 1e-12), distances,
                             &resolved, &upper);
  std::vector<int> left;
  double radius = 0.0;
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (resolved[candidates[c]]) continue;
    left.push_back(candidates[c]);
    radius = std::max(radius, std::isfinite(upper[c]) ? upper[c] : 2.0 * chord[c] + edge);
  }
  if (left.empty()) return written;
  // Slack for round-off between the two patches' solves of the same geodesic.
  radius = std::min(max_radius, radius * (1 + 1e-9) + 1e-12);
  return written + SolveOnPatch(ctx, left, point, from, radius, distances, &resolved, nullptr,
                                radius == max_radius ? &longer : nullptr);
}

// After the heat solve: exact distances for the pairs of one group whose heat distance is
// ≤ max_radius and which ResolveGroupLocally did not prove longer, on the patch of
// R = min(max_radius, 1.5 × largest such distance).
int RefineGroupLocally(const LocalContext& ctx, const std::vector<int>& group,
                       const std::vector<SurfacePoint>& from, const std::vector<SurfacePoint>& to,
                       double max_radius, const std::vector<char>& longer,
                       Eigen::VectorXd& distances, std::vector<char>& resolved) {
  std::vector<int> candidates;
  double largest = 0.0;
  for (int k : group)
    if (distances(k) <= max_radius && !longer[k])
      candidates.push_back(k), largest = std::max(largest, distances(k));
  if (candidates.empty()) return 0;
  const double radius = std::min(max_radius, 1.5 * largest + 1e-12);
  return SolveOnPatch(ctx, candidates, to[group.front()], from, radius, distances, &resolved);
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

std::vector<GeodesicErrorResult> ComputeGeodesicErrors(const TriangleMesh& target,
                                                       const std::vector<const SurfaceMap*>& maps,
                                                       const GroundTruth& gt,
                                                       const GeodesicErrorOptions& options) {
  for (const SurfaceMap* P : maps) {
    gt.Check(P->size(), target.num_faces());
    P->Check(target.num_faces(), 1e-6);
  }
  if (!(target.total_area() > 0.0)) throw InputError("geodesic error: target has zero area");
  const double normaliser = 1.0 / std::sqrt(target.total_area());

  // All distances share one solver: per map, the pairs of the ground truth and of its mirror
  // image, one block after another, so a point appearing in several is solved once.
  const int block = gt.size() * (gt.has_symmetric() ? 2 : 1);
  std::vector<SurfacePoint> from, to;
  for (const SurfaceMap* P : maps) {
    std::vector<SurfacePoint> mapped(gt.size());
    for (int k = 0; k < gt.size(); ++k) mapped[k] = (*P)[gt.source_vertices(k)];
    from.insert(from.end(), mapped.begin(), mapped.end());
    to.insert(to.end(), gt.target_points.begin(), gt.target_points.end());
    if (gt.has_symmetric()) {
      from.insert(from.end(), mapped.begin(), mapped.end());
      to.insert(to.end(), gt.symmetric_target_points.begin(), gt.symmetric_target_points.end());
    }
  }
  const auto groups = GroupByTarget(to, target.F());
  GeodesicMethod method = options.method;
  if (method == GeodesicMethod::kAuto)
    method = static_cast<int>(groups.size()) <= options.max_exact_sources ? GeodesicMethod::kExact
                                                                          : GeodesicMethod::kHeat;
  HeatDeviation deviation;
  std::vector<char> locally_exact(from.size(), 0);  // heat: pairs solved exactly on a patch

  Eigen::VectorXd distances(from.size());
  if (method == GeodesicMethod::kExact) {
    SolveAllGroups<ExactGeodesics>(target, groups, from, to, options.threads, distances);
  } else {
    // Short pairs first, exactly on small patches; the heat method then solves only the groups
    // with pairs left (on a large mesh with a good map, few), refined locally as before.
    std::vector<std::vector<int>> heat_groups = groups;
    std::optional<LocalContext> ctx;
    const double radius = options.local_exact_radius / normaliser;
    std::vector<char> longer(from.size(), 0);
    if (options.local_exact_radius > 0.0) {
      ctx.emplace(target);
      ParallelFor(static_cast<int>(groups.size()), options.threads, [&](int g) {
        ResolveGroupLocally(*ctx, groups[g], from, to, radius, distances, locally_exact, longer);
      });
      heat_groups.clear();
      for (const std::vector<int>& group : groups) {
        std::vector<int> left;
        for (int k : group)
          if (!locally_exact[k]) left.push_back(k);
        if (!left.empty()) heat_groups.push_back(std::move(left));
      }
    }
    SolveAllGroups<HeatGeodesics>(target, heat_groups, from, to, options.threads, distances);
    if (ctx) {
      ParallelFor(static_cast<int>(heat_groups.size()), options.threads, [&](int g) {
        RefineGroupLocally(*ctx, heat_groups[g], from, to, radius, longer, distances,
                           locally_exact);
      });
    }
    // The heat method's deviation, on groups it solved.
    const int samples =
        target.num_faces() > options.deviation_max_faces
            ? 0
            : std::min<int>(options.deviation_samples, static_cast<int>(heat_groups.size()));
    if (samples > 0) {
      HeatGeodesics heat(target);
      ExactGeodesics exact(target);
      const std::vector<SurfacePoint> vertices =
          SurfaceMap::FromVertexMap(
              Eigen::VectorXi::LinSpaced(target.num_vertices(), 0, target.num_vertices() - 1),
              target.F())
              .points();
      HeatDeviation& dev = deviation;
      double sum = 0.0, field_sum = 0.0;
      long field_count = 0;
      for (int s = 0; s < samples; ++s) {
        const auto& group = heat_groups[static_cast<size_t>(s) * heat_groups.size() / samples];
        // The group's own pairs (reported values) against exact, then the raw heat field; one
        // exact solve for both.
        std::vector<SurfacePoint> queries;
        for (int k : group) queries.push_back(from[k]);
        queries.insert(queries.end(), vertices.begin(), vertices.end());
        const Eigen::VectorXd exact_all = exact.Distances(to[group.front()], queries);
        const Eigen::VectorXd e = exact_all.tail(vertices.size());
        for (size_t j = 0; j < group.size(); ++j) {
          const double diff = std::abs(distances(group[j]) - exact_all(j)) * normaliser;
          sum += diff;
          dev.max_abs = std::max(dev.max_abs, diff);
          ++dev.sampled_pairs;
        }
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

  std::vector<GeodesicErrorResult> results(maps.size());
  for (size_t m = 0; m < maps.size(); ++m) {
    GeodesicErrorResult& result = results[m];
    const int offset = static_cast<int>(m) * block;
    result.source_vertices = gt.source_vertices;
    result.method_used = method;
    result.heat_deviation = deviation;
    if (method == GeodesicMethod::kHeat)
      result.locally_exact_pairs = static_cast<int>(std::count(
          locally_exact.begin() + offset, locally_exact.begin() + offset + block, char{1}));
    result.errors = distances.segment(offset, gt.size());
    if (gt.has_symmetric()) {
      result.symmetric_errors = distances.segment(offset + gt.size(), gt.size());
      result.mean_symmetric = gt.size() > 0 ? result.symmetric_errors.mean() : 0.0;
    }
    result.stats = SummarizeErrors(result.errors, options.curve_max, options.curve_samples);
  }
  return results;
}

GeodesicErrorResult ComputeGeodesicError(const TriangleMesh& target, const SurfaceMap& P,
                                         const GroundTruth& gt,
                                         const GeodesicErrorOptions& options) {
  return ComputeGeodesicErrors(target, {&P}, gt, options).front();
}

}  // namespace libmatch
