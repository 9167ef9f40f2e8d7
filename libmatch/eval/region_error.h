// Where a map is wrong, not only how much: the source is split into K regions (geodesic Voronoi
// cells of K farthest-point samples) and each region's mean error is compared with the overall
// median. A per-vertex tail (the mean of the 10 % worst vertices) is always heavy for a realistic
// map; a region whose mean is several times the median is a part sent to the wrong place (a limb
// on the torso, a swapped hand).
//
//   const SourceRegions regions = FarthestPointRegions(source, 20);
//   const RegionErrors r = SummarizeRegionErrors(regions, gt_source_vertices, errors);
//   r.worst_region_ratio   // worst region mean / median of all errors
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// A partition of a mesh's vertices.
struct SourceRegions {
  std::vector<int> samples;  // K sample vertices, in the order they were picked
  Eigen::VectorXi region;    // #V: index into samples of the nearest sample, −1 if unreachable
};

// K farthest-point samples by edge-path (Dijkstra) distance — the first is the vertex farthest
// from vertex 0, each next one the vertex farthest from all chosen (ties: the smaller id) — and
// every vertex assigned to its nearest sample. Deterministic; scale-invariant. K is clamped to
// #V; a vertex unreachable from every sample (another component, when K is smaller than the
// number of components) gets region −1. Throws InputError for K < 1 or an empty mesh.
SourceRegions FarthestPointRegions(const TriangleMesh& mesh, int num_regions);

struct RegionErrors {
  std::vector<int> samples;  // the partition's sample vertices (SourceRegions::samples)
  // Per region (index as in SourceRegions::samples): how many error samples fall in it and their
  // mean (0 when none).
  Eigen::VectorXi counts;
  Eigen::VectorXd means;
  int measured_regions = 0;  // regions holding at least one error sample
  int worst_region = -1;     // the region of largest mean (−1 without samples)
  double worst_region_mean = 0.0;
  double median = 0.0;  // median of all errors
  // worst_region_mean / median; 1 when both are 0, +∞ when only the median is 0.
  double worst_region_ratio = 0.0;
  double worst_decile_mean = 0.0;  // mean of the max(1, ⌊n/10⌋) largest errors
};

// errors: #n finite non-negative errors at the source vertices `vertices` (#n ids; repeats
// allowed). Samples whose vertex has region −1 count in the median and the worst decile only.
// Throws InputError on mismatched sizes, ids outside the partition, negative or non-finite errors.
RegionErrors SummarizeRegionErrors(const SourceRegions& regions, const Eigen::VectorXi& vertices,
                                   const Eigen::VectorXd& errors);

}  // namespace libmatch
