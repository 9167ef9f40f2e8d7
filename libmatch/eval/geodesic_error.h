// Geodesic error of a map against ground truth (paper §6.1): for each ground-truth pair
// (source vertex i, true target point g_i), the geodesic distance on the target between the mapped
// point P_i and g_i, divided by √(target area) so that meshes of any scale compare.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "libmatch/eval/error_statistics.h"
#include "libmatch/eval/ground_truth.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

enum class GeodesicMethod {
  kExact,  // CGAL Surface_mesh_shortest_path: exact, one sequence tree per distinct ground-truth
           // point
  kHeat,   // CGAL heat method, far cheaper per distinct point, + exact local patches for short
           // distances (GeodesicErrorOptions::local_exact_radius); long distances approximate
  kAuto,   // exact up to GeodesicErrorOptions::max_exact_sources distinct points, heat beyond
};

const char* GeodesicMethodName(GeodesicMethod method);
// "exact" | "heat" | "auto"; throws InputError otherwise.
GeodesicMethod ParseGeodesicMethod(const std::string& name);

struct GeodesicErrorOptions {
  GeodesicMethod method = GeodesicMethod::kAuto;
  int max_exact_sources = 64;
  // When the heat method is used, this many distinct ground-truth points (evenly spread over the
  // list) are also solved exactly and the difference is reported. 0 disables the check.
  int deviation_samples = 8;
  // ... but only on targets with at most this many faces: each sample is one exact solve on the
  // whole mesh (≈ 2 s at 10K faces, many minutes and > 4 GB at 160K).
  int deviation_max_faces = 50000;
  double curve_max = 0.25;  // cumulative curve on [0, curve_max] (normalised geodesic units)
  int curve_samples = 101;
  // Worker threads for the geodesic solves (each holds its own copy of the solver); 0 = all cores.
  int threads = 1;
  // Heat method only: pairs whose distance is at most this (normalised units) are computed
  // exactly on a patch of target faces that can hold their geodesic (faces meeting the ellipsoid
  // |x − g| + |x − p| ≤ R around the two points, R sized by their distance, not by the mesh
  // resolution). The patch result is exact when it is ≤ R (a shorter geodesic cannot leave the
  // ellipsoid), so these pairs carry no heat error; the others keep the heat value. 0 disables.
  // Covers the small errors the curve is made of.
  double local_exact_radius = 0.1;
};

// Geodesic distances d(from_k, to_k) on `mesh` for k = 0 … #pairs−1; one geodesic solve per
// distinct `to` point, spread over `threads` workers. method must be kExact or kHeat.
Eigen::VectorXd PairedGeodesicDistances(const TriangleMesh& mesh,
                                        const std::vector<SurfacePoint>& from,
                                        const std::vector<SurfacePoint>& to, GeodesicMethod method,
                                        int threads = 1);

struct HeatDeviation {
  int sampled_sources = 0;  // distinct ground-truth points solved both ways
  int sampled_pairs = 0;
  // Reported (heat, after the local exact refinement) vs exact, over the sampled pairs,
  // normalised by √area.
  double mean_abs = 0.0;
  double max_abs = 0.0;
  // Raw heat vs exact over every vertex of the mesh for the sampled sources (the whole distance
  // field, without refinement).
  double field_mean_abs = 0.0;
  double field_max_abs = 0.0;
};

struct GeodesicErrorResult {
  Eigen::VectorXi source_vertices;   // #pairs, as in the ground truth
  Eigen::VectorXd errors;            // #pairs, normalised geodesic error per pair
  Eigen::VectorXd symmetric_errors;  // #pairs against the mirrored ground truth, or empty
  ErrorStatistics stats;             // of `errors`
  double mean_symmetric = 0.0;       // mean of symmetric_errors (when given)
  GeodesicMethod method_used = GeodesicMethod::kExact;
  HeatDeviation heat_deviation;  // filled when method_used == kHeat
  int locally_exact_pairs = 0;   // heat: pairs recomputed exactly on a patch (see options)
};

// P: one target SurfacePoint per source vertex (#V rows). Throws InputError on mismatched inputs,
// SolveError if a geodesic solver returns NaN (never passed on).
GeodesicErrorResult ComputeGeodesicError(const TriangleMesh& target, const SurfaceMap& P,
                                         const GroundTruth& gt,
                                         const GeodesicErrorOptions& options = {});

// The same for several maps onto one target against one ground truth (e.g. the initial and the
// final map of a run), in one pass: each distinct ground-truth point is solved once for all of
// them. Exact distances are the same as one map at a time; with the heat method a pair may be
// certified exactly on a patch where, alone, it kept its heat value (patches are sized by all
// the maps' points), and heat_deviation is shared. One result per map, in order.
std::vector<GeodesicErrorResult> ComputeGeodesicErrors(const TriangleMesh& target,
                                                       const std::vector<const SurfaceMap*>& maps,
                                                       const GroundTruth& gt,
                                                       const GeodesicErrorOptions& options = {});

}  // namespace libmatch
