#include "libmatch/eval/region_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/eval/error_statistics.h"
#include "libmatch/mesh/edge_path_distances.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// The vertex of largest distance; +∞ (unreachable) beats every finite value, ties go to the
// smaller id.
int Farthest(const Eigen::VectorXd& distance) {
  int best = 0;
  for (int v = 1; v < distance.size(); ++v)
    if (distance(v) > distance(best)) best = v;
  return best;
}

}  // namespace

SourceRegions FarthestPointRegions(const TriangleMesh& mesh, int num_regions) {
  const int n = mesh.num_vertices();
  if (n == 0) throw InputError("regions: the mesh has no vertices");
  if (num_regions < 1)
    throw InputError("regions: need at least 1 region, got " + std::to_string(num_regions));
  const int k = std::min(num_regions, n);
  SourceRegions out;
  out.region = Eigen::VectorXi::Constant(n, -1);
  // nearest(v): distance of v to the closest sample so far.
  Eigen::VectorXd nearest = EdgePathDistances(mesh.V(), mesh.F(), {0}).col(0);
  int next = Farthest(nearest);
  nearest.setConstant(std::numeric_limits<double>::infinity());
  for (int s = 0; s < k; ++s) {
    out.samples.push_back(next);
    const Eigen::VectorXd d = EdgePathDistances(mesh.V(), mesh.F(), {next}).col(0);
    for (int v = 0; v < n; ++v)
      if (d(v) < nearest(v)) nearest(v) = d(v), out.region(v) = s;
    next = Farthest(nearest);
  }
  return out;
}

RegionErrors SummarizeRegionErrors(const SourceRegions& regions, const Eigen::VectorXi& vertices,
                                   const Eigen::VectorXd& errors) {
  if (vertices.size() != errors.size())
    throw InputError("region errors: " + std::to_string(vertices.size()) + " vertices but " +
                     std::to_string(errors.size()) + " errors");
  const int k = static_cast<int>(regions.samples.size());
  RegionErrors r;
  r.samples = regions.samples;
  r.counts = Eigen::VectorXi::Zero(k);
  r.means = Eigen::VectorXd::Zero(k);
  for (Eigen::Index i = 0; i < errors.size(); ++i) {
    const int v = vertices(i);
    if (v < 0 || v >= regions.region.size())
      throw InputError("region errors: vertex " + std::to_string(v) + " outside the " +
                       std::to_string(regions.region.size()) + " partitioned vertices");
    if (!std::isfinite(errors(i)) || errors(i) < 0.0)
      throw InputError("region errors: error " + std::to_string(i) + " is negative or not finite");
    const int region = regions.region(v);
    if (region < 0) continue;
    ++r.counts(region);
    r.means(region) += errors(i);
  }
  for (int g = 0; g < k; ++g) {
    if (r.counts(g) == 0) continue;
    r.means(g) /= r.counts(g);
    ++r.measured_regions;
    if (r.worst_region < 0 || r.means(g) > r.worst_region_mean)
      r.worst_region = g, r.worst_region_mean = r.means(g);
  }
  const Eigen::Index n = errors.size();
  if (n > 0) {
    Eigen::VectorXd sorted = errors;
    std::sort(sorted.data(), sorted.data() + n);
    r.median = SortedQuantile(sorted, 0.5);
    const Eigen::Index worst = std::max<Eigen::Index>(1, n / 10);
    r.worst_decile_mean = sorted.tail(worst).mean();
  }
  if (r.median > 0.0)
    r.worst_region_ratio = r.worst_region_mean / r.median;
  else
    r.worst_region_ratio =
        r.worst_region_mean > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
  return r;
}

}  // namespace libmatch
